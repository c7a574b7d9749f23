#pragma once
// `crplan benchmark CONFIG --out DIR --slurm [--shards N] …`: the benchmark's runs as a Slurm job array of
// N shards (`--shard K/N`) and a merge job (`--merge N`) that writes DIR/<name>.log, .db and .png.
#include "crplan/cluster/SlurmJobs.hpp"

#include <string>

namespace crplan
{
    /// Checks the config and the shard count (at most the runs per planner) before submitting. The
    /// shards run with --resume, so that a requeued or resubmitted shard continues its journal;
    /// progress comes from the journals. False when the merge failed (runOnSlurm).
    [[nodiscard]] bool runBenchmarkOnSlurm(const std::string &config, const std::string &out, const SlurmOptions &options);
} // namespace crplan
