#pragma once
// Running a benchmark file with ompl::tools::Benchmark: one problem of the scene (start → the
// config's leg), every configured planner, `runs` runs each, optionally only one shard of them;
// each run in a child process, kept in a journal (benchmarks/README.md, "Crashes, hangs and resuming").
#include "crplan/experiment/BenchmarkConfig.hpp"
#include "crplan/experiment/RunJournal.hpp"
#include "crplan/io/Interruption.hpp"

#include <ompl/tools/benchmark/Benchmark.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace crplan
{
    /// The K-th of N slices of a benchmark's runs (1 ≤ K ≤ N).
    struct Shard
    {
        unsigned index{1}, count{1};
    };

    /// Parses "K/N"; throws InputError naming the text.
    Shard parseShard(const std::string &text);

    /// Global run indices [first, first + count): the runs split into N contiguous chunks, the first
    /// (runs mod N) chunks one run longer. Throws InputError when the shard would be empty.
    struct RunRange
    {
        unsigned first{0}, count{0};
    };
    RunRange shardRuns(unsigned runs, Shard shard);

    /// "<name>" unsharded, "<name>.shardK-of-N" otherwise: the stem of the output files.
    std::string outputStem(const BenchmarkConfig &config, Shard shard);

    /// The seed of global run `run`: the samplers a planner allocates in that run draw from it.
    std::uint32_t runSeed(std::uint32_t seed, unsigned run);

    /// The text that ties a run journal to this benchmark and shard: every setting that changes what
    /// the runs are (scene, leg, objective, planners and parameters, runs, limits, seed, simplify).
    std::string journalIdentity(const BenchmarkConfig &config, Shard shard);

    /// The journal of this benchmark and shard: its identity, planner labels and runs.
    JournalPlan journalPlan(const BenchmarkConfig &config, Shard shard);

    /// After each run: what it was, how it ended, and where the benchmark stands.
    struct RunReport
    {
        std::string planner; ///< label
        unsigned run{0};     ///< global run index
        std::size_t done{0}, total{0}; ///< runs recorded in this shard (resumed ones included), over all planners
        ompl::base::PlannerStatus::StatusType status{ompl::base::PlannerStatus::UNKNOWN};
        bool solved{false};   ///< an exact solution
        bool killed{false};   ///< stopped by the time or memory watchdog
        double time{0.0};     ///< OMPL's "time REAL" of the run (the wall time when it did not finish)
        std::size_t crashes{0}; ///< crashed runs so far (status CRASH), resumed ones included
        double eta{-1.0};     ///< seconds until the shard is done at this session's pace; < 0 when unknown
    };
    using ProgressReport = std::function<void(const RunReport &)>;

    struct BenchmarkResult
    {
        std::string log; ///< OMPL's log format, the real OMPL version on the first line
        ompl::tools::Benchmark::CompleteExperiment experiment;
    };

    /// Makes the planner a benchmark file names (by default the registry's makePlanner): a benchmark
    /// of planners of one's own, or of misbehaving ones in tests.
    using PlannerFactory =
        std::function<ompl::base::PlannerPtr(const std::string &name, const ompl::base::SpaceInformationPtr &si)>;

    /// Stopped by SIGINT, SIGTERM or SIGHUP: the runs finished before it are in the journal.
    class BenchmarkInterrupted : public io::Interrupted
    {
    public:
        using io::Interrupted::Interrupted;
    };

    /// Runs the benchmark (or one shard of it): every run of every planner not yet in the journal at
    /// `journalPath` (opened in `mode` for journalIdentity(config, shard) once the planners are made),
    /// each in a child process of its own (detail/ChildProcess.hpp), each appended to the journal when
    /// it ends, then the log of all the journal's runs.
    ///
    /// A run that crashes is recorded with status CRASH, one that outlives its time limit by OMPL's
    /// 25 % plus 2 s (plus the time limit again with `simplify`) is killed and recorded as TIMEOUT,
    /// one whose memory grows past 1.25 × the memory limit is killed and recorded as ABORT; those runs
    /// carry "signal INTEGER" (0 when the child exited, with "exit status INTEGER") and, when killed,
    /// "killed BOOLEAN". Besides OMPL's per-run properties,
    /// each finished run records "collision checks INTEGER" (the planner's own state validity checks),
    /// the final values of the planner's progress properties (iterations, expansions, evaluations,
    /// best cost…) and, when a path was found, "eta1 REAL" … "eta6 REAL" of it (docs/path-measures.md).
    /// Every run starts from the same state, seeded with runSeed(seed, run): its result does not
    /// depend on which runs came before, in this process, a resumed one or another shard.
    /// Unknown planner names, leg targets and parameter names or values throw InputError naming the
    /// file and key, before anything runs. SIGINT, SIGTERM or SIGHUP (io/Interruption.hpp: the
    /// benchmark defers them) stop it after the run in flight, which the signal may have ended too,
    /// with BenchmarkInterrupted.
    BenchmarkResult runBenchmark(const BenchmarkConfig &config, Shard shard, const std::string &journalPath,
                                 RunJournal::Mode mode, const ProgressReport &progress = {},
                                 const PlannerFactory &factory = {});

    /// The log of all runs of a benchmark run as `shards` shards, from the shards' journals
    /// (`journalOf(shard)` names each file): the same as one unsharded run's, its experiment
    /// parameter "shards" aside. InputError naming the journal when one is missing, belongs to another
    /// benchmark or lacks runs.
    BenchmarkResult mergeBenchmark(const BenchmarkConfig &config, unsigned shards,
                                   const std::function<std::string(Shard)> &journalOf,
                                   const PlannerFactory &factory = {});
} // namespace crplan
