#pragma once
// Running a benchmark file with ompl::tools::Benchmark: one problem of the scene (start → the
// config's leg), every configured planner, `runs` runs each, optionally only one shard of them.
#include "crplan/experiment/BenchmarkConfig.hpp"

#include <ompl/tools/benchmark/Benchmark.h>

#include <functional>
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

    struct RunReport
    {
        std::string planner; ///< label
        unsigned run{0};     ///< global run index
        std::size_t done{0}, total{0}; ///< runs finished in this shard, over all planners
        bool solved{false};
        double time{0.0};
    };
    using ProgressReport = std::function<void(const RunReport &)>;

    struct BenchmarkResult
    {
        std::string log; ///< OMPL's log format, the real OMPL version on the first line
        ompl::tools::Benchmark::CompleteExperiment experiment;
    };

    /// Runs the benchmark (or one shard of it). Besides OMPL's per-run properties, each run records
    /// "collision checks INTEGER" (the planner's own state validity checks), the final values of the
    /// planner's progress properties (iterations, expansions, evaluations, best cost…) and, when a
    /// path was found, "eta1 REAL" … "eta6 REAL" of it (docs/path-measures.md). Unknown planner names, leg
    /// targets and parameter names or values throw InputError naming the file and key, before
    /// anything runs.
    BenchmarkResult runBenchmark(const BenchmarkConfig &config, Shard shard, const ProgressReport &progress = {});
} // namespace crplan
