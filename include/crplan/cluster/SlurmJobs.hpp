#pragma once
// Running a sharded crplan command on a Slurm cluster (benchmarks/README.md, "Slurm"): one job array whose
// task K runs the command with `--shard K/N`, and a merge job, run once every shard has ended, that runs
// it with `--merge N`. The scripts are written to DIR/slurm/ so that they can be read and resubmitted;
// the Slurm commands (sbatch, scontrol, sacct, scancel) are the cluster's own, found on PATH.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace crplan
{
    struct SlurmOptions
    {
        bool slurm{false};
        unsigned shards{4};
        std::vector<std::string> sbatchArgs; ///< each written to both scripts as an #SBATCH line
        bool detach{false};                  ///< submit, print the job ids, do not follow
    };

    /// What one shard has finished so far, as read from its files.
    struct ShardProgress
    {
        std::size_t done{0};    ///< runs finished
        std::size_t crashes{0}; ///< of those, runs that crashed
    };

    struct SlurmWork
    {
        std::string name;          ///< the job name's tail: jobs are named crplan-<name>, crplan-<name>-merge
        std::filesystem::path dir; ///< the absolute output directory; the scripts and job output go to dir/slurm
        /// The crplan command line with absolute paths (the executable first), without --shard or --merge.
        std::vector<std::string> command;
        /// Options only the shards get, after --shard K/N (e.g. --resume, so that a task Slurm requeues
        /// or a user resubmits continues where it stopped).
        std::vector<std::string> shardOptions;
        std::size_t runs{0}; ///< over all shards
        /// Shard K's (1-based, of N) progress from its files; called while the jobs run.
        std::function<ShardProgress(unsigned shard, unsigned shards)> progress;
    };

    struct SlurmScripts
    {
        std::string shards; ///< the array job's script: task K runs the command with --shard K/N
        std::string merge;  ///< the merge job's script: the command with --merge N
    };

    /// The two scripts for `options.shards` shards. InputError on an --sbatch-arg that is not an
    /// option or that an #SBATCH line cannot hold (white space), or on --shards 0.
    SlurmScripts slurmScripts(const SlurmWork &work, const SlurmOptions &options);

    /// Where the array job's task K writes its standard error (dir/slurm/shard-K.err; its stdout goes
    /// to shard-K.out).
    std::filesystem::path shardErrors(const std::filesystem::path &dir, unsigned shard);

    /// The absolute path of the running crplan executable, for the job scripts.
    std::string runningExecutable();

    /// Writes the scripts, submits the array and the merge job, then (unless detached) reports
    /// progress on stderr until the merge job has ended and passes on the merge's own stdout and stderr.
    /// InputError when sbatch is not on PATH or refuses a job. When the merge job fails: names the
    /// shards that did not complete and quotes the merge's messages on stderr, and returns false.
    [[nodiscard]] bool runOnSlurm(const SlurmWork &work, const SlurmOptions &options);
} // namespace crplan
