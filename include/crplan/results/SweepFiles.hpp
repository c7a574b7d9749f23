#pragma once
// The thesis sweep's output files (docs/experiment.md): DIR/runs.csv (one row per weight vector),
// DIR/summary.json (the settings, the counts, each run's verdict) and DIR/weights.png (the thesis'
// weight octant), and reading the first two back, so that the shards of a sharded sweep can be merged.
#include "crplan/experiment/BenchmarkRun.hpp"
#include "crplan/experiment/ThesisExperiment.hpp"

#include <filesystem>
#include <vector>

namespace crplan
{
    /// One cell of a run's runs.csv row: its column and value (index, the state counts and valid, 0
    /// or 1, are whole numbers).
    struct SweepCell
    {
        const char *column;
        double value;
        bool whole;
    };

    /// A run's runs.csv row, column by column in the file's order: the sweep's schema, which Python's
    /// rows (crplan.thesis_sweep) share.
    std::vector<SweepCell> sweepRow(const SweepRun &run);

    /// InputError naming the first of the files writeSweepFiles writes into `dir` (which need not
    /// exist yet) that cannot be written there, checked before the sweep runs.
    void checkSweepFiles(const std::filesystem::path &dir);

    /// The three files, all or none (io::OutputSet); `dir` must exist.
    void writeSweepFiles(const SweepSettings &settings, const SweepResult &result, const std::filesystem::path &dir);

    /// The result whose files writeSweepFiles wrote into `dir`: every run as it was (the weights
    /// from their index, the numbers as runs.csv printed them) and the sweep's time. InputError
    /// naming the file when one is missing or malformed, or was written for other settings.
    SweepResult readSweepFiles(const SweepSettings &settings, const std::filesystem::path &dir);

    /// The shard's contiguous slice of the sweep's weight indices (ascending), split as a benchmark's
    /// runs are (crplan::shardRuns); InputError naming --shard when there are more shards than weights.
    std::vector<std::size_t> shardWeights(const SweepSettings &settings, Shard shard);

    /// Where `--shard K/N` writes its files: DIR/shardK-of-N.
    std::filesystem::path shardDirectory(const std::filesystem::path &dir, Shard shard);

    /// DIR/shard1-of-N … DIR/shardN-of-N (N = `count`) as one sweep would have written them, the
    /// sweep's time the sum of the shards'. InputError naming --merge and the shard that is missing,
    /// was run with other settings or holds other weights.
    SweepResult mergeSweepShards(const SweepSettings &settings, const std::filesystem::path &dir, unsigned count);
} // namespace crplan
