#include "SlurmOptions.hpp"

#include "OptionRanges.hpp"

namespace crplan::cli
{
    CLI::Option *addSlurmOptions(CLI::App &command, SlurmOptions &options)
    {
        CLI::Option *slurm =
            command.add_flag("--slurm", options.slurm,
                             "run as a Slurm job array of --shards shards and a merge job (benchmarks/README.md)");
        command.add_option("--shards", options.shards, "with --slurm: how many array tasks (default 4)")
            ->check(atLeast(1))
            ->needs(slurm);
        command
            .add_option("--sbatch-arg", options.sbatchArgs,
                        "with --slurm: an sbatch option for both jobs, e.g. --sbatch-arg=--partition=short "
                        "(repeatable)")
            ->needs(slurm);
        command.add_flag("--detach", options.detach, "with --slurm: submit, print the job ids and return")
            ->needs(slurm);
        return slurm;
    }
} // namespace crplan::cli
