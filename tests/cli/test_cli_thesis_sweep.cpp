// `crplan thesis-sweep`, run as a subprocess: a subset of the weights writes one CSV row per weight,
// the summary and the weight-octant picture, whatever the thread count; bad input writes nothing.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "PngImage.hpp"

#include "crplan/render/Charts.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace crplan;
using crplan::test::readFile;
using crplan::test::runCrplan;

namespace
{
    /// CSV rows as cells, header first.
    std::vector<std::vector<std::string>> readCsv(const std::string &path)
    {
        std::vector<std::vector<std::string>> rows;
        std::istringstream lines(readFile(path));
        std::string line;
        while (std::getline(lines, line))
        {
            std::vector<std::string> cells;
            std::istringstream row(line);
            std::string cell;
            while (std::getline(row, cell, ','))
                cells.push_back(cell);
            rows.push_back(cells);
        }
        return rows;
    }

    /// Every cell but the run times, which are the only thing allowed to differ between runs.
    std::vector<std::vector<std::string>> withoutTimes(std::vector<std::vector<std::string>> rows)
    {
        for (auto &row : rows)
            row.pop_back();
        return rows;
    }

    /// Planar weights whose runs end within ~50 iterations per leg (cheap under ASan too, with the
    /// thesis' cheaper body model), out of order: two reach the goal, 55 does not.
    const std::string cheapSubset = "55,0,9";
} // namespace

TEST(CliThesisSweep, SubsetWritesOneRowPerWeightAndCountsTheValidOnes)
{
    test::TempDir one, two;
    for (const auto *dir : {&one, &two})
    {
        const std::string threads = dir == &one ? "1" : "2";
        const auto r = runCrplan({"thesis-sweep", "--experiment", "planar", "--thesis-compat", "--weights", cheapSubset,
                                  "--threads", threads, "--out", dir->path().string()});
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        EXPECT_NE(r.err.find("[3/3]"), std::string::npos) << r.err;
    }
    const auto rows = readCsv(one.file("runs.csv"));
    ASSERT_EQ(rows.size(), 1u + 3u);
    EXPECT_EQ(rows[0].front(), "index");
    EXPECT_EQ(rows[0].back(), "time_s");
    const auto summary = nlohmann::json::parse(readFile(one.file("summary.json")));
    std::size_t validRows = 0;
    for (std::size_t k = 1; k < rows.size(); ++k)
    {
        ASSERT_EQ(rows[k].size(), rows[0].size());
        validRows += rows[k][7] == "1";
        EXPECT_EQ(summary["runs"][k - 1]["index"].get<std::size_t>(), std::stoul(rows[k][0]));
        EXPECT_EQ(summary["runs"][k - 1]["valid"].get<bool>(), rows[k][7] == "1");
    }
    // In weight order, whatever order they were given in.
    EXPECT_EQ(rows[1][0], "0");
    EXPECT_EQ(rows[2][0], "9");
    EXPECT_EQ(rows[3][0], "55");
    EXPECT_EQ(summary["valid_count"].get<std::size_t>(), validRows);
    EXPECT_EQ(summary["runs_count"].get<std::size_t>(), 3u);
    const test::PngImage picture(one.file("weights.png"));
    EXPECT_EQ(picture.width(), weightOctantWidth);
    EXPECT_EQ(picture.height(), weightOctantHeight);
    // The thread count changes nothing but the times.
    EXPECT_EQ(withoutTimes(rows), withoutTimes(readCsv(two.file("runs.csv"))));
}

TEST(CliThesisSweep, SafetyMarginOverridesTheSceneInEveryFile)
{
    // Default mode, planar weight 3: it grazes the pipe at margin 0 (benchmarks/thesis/RESULTS.md).
    test::TempDir zero, margined;
    for (const auto *dir : {&zero, &margined})
    {
        std::vector<std::string> args{"thesis-sweep", "--experiment", "planar", "--weights", "3", "--threads", "1",
                                      "--out", dir->path().string()};
        if (dir == &margined)
            args.insert(args.end(), {"--safety-margin", "0.5"});
        const auto r = runCrplan(args);
        ASSERT_EQ(r.exitCode, 0) << r.describe();
    }
    const auto summaryAt0 = nlohmann::json::parse(readFile(zero.file("summary.json")));
    const auto summaryAtHalf = nlohmann::json::parse(readFile(margined.file("summary.json")));
    EXPECT_EQ(summaryAt0["safety_margin"].get<double>(), 0.0);
    EXPECT_EQ(summaryAtHalf["safety_margin"].get<double>(), 0.5);
    EXPECT_EQ(summaryAtHalf["grazing_count"].get<std::size_t>(), 0u);
    const auto rowsAt0 = readCsv(zero.file("runs.csv")), rowsAtHalf = readCsv(margined.file("runs.csv"));
    ASSERT_EQ(rowsAt0.size(), 2u);
    ASSERT_EQ(rowsAtHalf.size(), 2u);
    const std::size_t column = std::size_t(
        std::find(rowsAt0[0].begin(), rowsAt0[0].end(), "min_clearance") - rowsAt0[0].begin());
    ASSERT_LT(column, rowsAt0[0].size());
    // At margin 0 the walk comes within a chord's sagitta of the pipe (the conservative body keeps
    // that much, docs/kinematics.md §3); the margin keeps it 0.5 cm away.
    EXPECT_LT(std::stod(rowsAt0[1][column]), 0.01);
    EXPECT_GT(std::stod(rowsAtHalf[1][column]), 0.5);
}

TEST(CliThesisSweep, BadInputExitsTwoAndWritesNothing)
{
    test::TempDir dir;
    const std::string blocker = dir.write("a-file", "x");
    const std::string out = dir.file("out");
    const std::vector<std::vector<std::string>> cases = {
        {"--experiment", "planer", "--out", out},
        {"--experiment", "planar", "--step", "0", "--out", out},
        {"--experiment", "planar", "--step", "-1", "--out", out},
        {"--experiment", "planar", "--step", "nan", "--out", out},
        {"--experiment", "planar", "--attractive", "eq51", "--out", out},
        {"--experiment", "planar", "--weights", "64", "--out", out},
        {"--experiment", "planar", "--weights", "1,x", "--out", out},
        {"--experiment", "planar", "--weights", "1,,2", "--out", out},
        {"--experiment", "planar", "--weights", "", "--out", out}, // issue #18 row 18: not all 64
        {"--experiment", "planar", "--weights", "1,", "--out", out},
        {"--experiment", "planar", "--weights", ",1", "--out", out},
        {"--experiment", "planar", "--weights", "-1", "--out", out},
        {"--experiment", "planar", "--weights", "2,2", "--out", out},
        {"--experiment", "planar", "--safety-margin", "-1", "--out", out},
        {"--experiment", "planar", "--safety-margin", "nan", "--out", out},
        {"--experiment", "planar", "--safety-margin", "20", "--out", out}, // the start clears the pipe by 17
        {"--experiment", "planar", "--weights", "0", "--out", blocker + "/sub"},
    };
    for (auto args : cases)
    {
        args.insert(args.begin(), "thesis-sweep");
        const auto r = runCrplan(args);
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_NE(r.err.find("error"), std::string::npos) << r.describe();
        EXPECT_FALSE(std::filesystem::exists(out)) << r.describe();
    }
    // Not a number: CLI11's own usage error, naming the option.
    const auto r = runCrplan({"thesis-sweep", "--experiment", "planar", "--safety-margin", "wide", "--out", out});
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("--safety-margin"), std::string::npos) << r.describe();
    EXPECT_FALSE(std::filesystem::exists(out)) << r.describe();
}

// Issue #18 row 17: more threads than runs would only be idle (100000 exhausted the process limit).
TEST(CliThesisSweep, ThreadsAreCappedAtTheRunsAndSaySo)
{
    test::TempDir dir;
    const auto r = runCrplan({"thesis-sweep", "--experiment", "planar", "--weights", "0,1", "--threads", "100000",
                              "--out", dir.file("out")});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_NE(r.err.find("--threads 100000 capped at 2"), std::string::npos) << r.err;
    EXPECT_EQ(readCsv(dir.file("out/runs.csv")).size(), 3u) << r.describe(); // header and two runs
}

TEST(CliThesisSweep, ShardsMergeIntoTheFilesOfOneSweep)
{
    test::TempDir whole, sharded;
    const std::vector<std::string> sweep{"thesis-sweep", "--experiment", "planar", "--thesis-compat", "--weights",
                                         cheapSubset, "--threads", "1"};
    const auto with = [&](std::vector<std::string> more)
    {
        std::vector<std::string> args = sweep;
        args.insert(args.end(), more.begin(), more.end());
        return runCrplan(args);
    };
    ASSERT_EQ(with({"--out", whole.path().string()}).exitCode, 0);
    for (const char *shard : {"1/2", "2/2"})
    {
        const auto r = with({"--out", sharded.path().string(), "--shard", shard});
        ASSERT_EQ(r.exitCode, 0) << r.describe();
    }
    // Contiguous slices of the ascending indices: 0 and 9, then 55.
    EXPECT_EQ(readCsv(sharded.file("shard1-of-2/runs.csv")).size(), 1u + 2u);
    EXPECT_EQ(readCsv(sharded.file("shard2-of-2/runs.csv"))[1][0], "55");

    const auto merged = with({"--out", sharded.path().string(), "--merge", "2"});
    ASSERT_EQ(merged.exitCode, 0) << merged.describe();
    EXPECT_EQ(withoutTimes(readCsv(sharded.file("runs.csv"))), withoutTimes(readCsv(whole.file("runs.csv"))));
    auto summary = nlohmann::json::parse(readFile(sharded.file("summary.json")));
    auto reference = nlohmann::json::parse(readFile(whole.file("summary.json")));
    summary.erase("time_s");
    reference.erase("time_s");
    EXPECT_EQ(summary, reference);
    EXPECT_EQ(readFile(sharded.file("weights.png")), readFile(whole.file("weights.png")));

    // A missing shard, shards of other settings and --merge with --shard are refused.
    const auto missing = with({"--out", sharded.path().string(), "--merge", "3"});
    EXPECT_EQ(missing.exitCode, 2) << missing.describe();
    EXPECT_NE(missing.err.find("--merge 3: shard 1 did not finish"), std::string::npos) << missing.err;
    EXPECT_NE(missing.err.find("shard1-of-3/summary.json: missing"), std::string::npos) << missing.err;
    const auto other = with({"--out", sharded.path().string(), "--merge", "2", "--obstacle", "obs2"});
    EXPECT_EQ(other.exitCode, 2) << other.describe();
    EXPECT_NE(other.err.find("obstacle is \"obs1\", but this sweep has \"obs2\""), std::string::npos) << other.err;
    EXPECT_EQ(with({"--out", sharded.path().string(), "--merge", "2", "--shard", "1/2"}).exitCode, 2);
}
