// The thesis experiment (docs/experiment.md): its 64 weight vectors, the sweep runner and `crplan thesis-sweep`.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "InputErrors.hpp"
#include "PngImage.hpp"

#include "crplan/render/Charts.hpp"
#include "crplan/experiment/ThesisExperiment.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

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

TEST(ThesisWeights, AreTheSixtyFourUnitVectorsOfTheFirstOctant)
{
    const auto weights = thesisWeights();
    ASSERT_EQ(weights.size(), 64u);
    std::set<std::tuple<double, double, double>> distinct;
    for (const PotentialWeights &w : weights)
    {
        EXPECT_NEAR(w.alpha * w.alpha + w.beta * w.beta + w.lambda * w.lambda, 1.0, 1e-12);
        EXPECT_GE(w.alpha, 0.0);
        EXPECT_GE(w.beta, 0.0);
        EXPECT_GE(w.lambda, 0.0);
        distinct.insert({w.alpha, w.beta, w.lambda});
    }
    EXPECT_EQ(distinct.size(), 64u);
    // The reference vector first, (0, 0, 1) last.
    EXPECT_NEAR(weights.front().alpha, std::cos(M_PI / 16), 1e-15);
    EXPECT_EQ(weights.front().beta, 0.0);
    EXPECT_NEAR(weights.front().lambda, std::sin(M_PI / 16), 1e-15);
    EXPECT_EQ(weights.back().alpha, 0.0);
    EXPECT_EQ(weights.back().beta, 0.0);
    EXPECT_EQ(weights.back().lambda, 1.0);
}

TEST(ThesisWeights, FollowTheSevenByNineGrid)
{
    // (cos a·cos b, cos a·sin b, sin a) for a = iπ/16, i = 1…7 (outer) and b = jπ/16, j = 0…8.
    const auto weights = thesisWeights();
    for (int i = 1; i <= 7; ++i)
        for (int j = 0; j <= 8; ++j)
        {
            const PotentialWeights &w = weights[std::size_t(9 * (i - 1) + j)];
            EXPECT_NEAR(std::asin(w.lambda), i * M_PI / 16, 1e-12) << i << "," << j;
            EXPECT_NEAR(std::atan2(w.beta, w.alpha), j * M_PI / 16, 1e-12) << i << "," << j;
        }
}

TEST(ThesisSweep, ReferenceWeightReachesTheGoalExactlyInThesisMode)
{
    // docs/planners.md reference outcome: planar, δ = 1, OBS1, eq. 49, (cos π/16, 0, sin π/16).
    SweepSettings settings;
    settings.thesisCompat = true;
    settings.weights = {0};
    settings.threads = 1;
    const SweepResult result = runThesisSweep(settings);
    ASSERT_EQ(result.runs.size(), 1u);
    const SweepRun &run = result.runs[0];
    EXPECT_TRUE(run.valid()) << run.invalidReason;
    EXPECT_LT(run.goalDistance, 1e-9);
    EXPECT_GT(run.statesLeg1, 0u);
    EXPECT_GT(run.statesLeg2, 0u);
    EXPECT_EQ(result.validCount(), 1u);
    // The path moves and stays clear of the pipe: positive, finite measures.
    EXPECT_GT(run.measures.eta1, 0.0);
    EXPECT_GT(run.measures.eta4, 0.0);
    EXPECT_TRUE(std::isfinite(run.measures.eta2));
    EXPECT_GE(run.measures.eta2, run.measures.eta3);
    EXPECT_GT(run.measures.eta6, 0.0);
    EXPECT_LE(run.measures.eta6, 1.0 + 1e-9); // within the Jones limits
}

TEST(ThesisSweep, BadSettingsAreRejectedBeforeAnyRun)
{
    const auto rejected = [](auto change, std::initializer_list<std::string> parts)
    {
        SweepSettings settings;
        change(settings);
        test::expectInputError([&] { checkSweepSettings(settings); }, parts);
    };
    rejected([](SweepSettings &s) { s.weights = {64}; }, {"64", "out of range"});
    rejected([](SweepSettings &s) { s.weights = {3, 3}; }, {"3", "twice"});
    rejected([](SweepSettings &s) { s.step = 0.0; }, {"step"});
    rejected([](SweepSettings &s) { s.step = std::nan(""); }, {"step"});
    rejected([](SweepSettings &s) { s.attractive = "eq51"; }, {"eq51"});
    rejected([](SweepSettings &s) { s.obstacle = "obs3"; }, {"obs3"});
    EXPECT_THROW(parseThesisExperiment("planer"), InputError);
}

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
        {"--experiment", "planar", "--weights", "-1", "--out", out},
        {"--experiment", "planar", "--weights", "2,2", "--out", out},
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
}
