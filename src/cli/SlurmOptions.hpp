#pragma once
// The Slurm options of `crplan benchmark` and `crplan thesis-sweep` (benchmarks/README.md, "Slurm").
#include "crplan/cluster/SlurmJobs.hpp"

#include <CLI/CLI.hpp>

namespace crplan::cli
{
    /// --slurm, --shards N, --sbatch-arg ARG (repeatable), --detach; returns --slurm.
    CLI::Option *addSlurmOptions(CLI::App &command, SlurmOptions &options);
} // namespace crplan::cli
