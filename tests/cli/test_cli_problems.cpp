// `crplan problems generate/list` and a benchmark naming problem sets, run as subprocesses: the same
// arguments give the same files, every problem's start and goal pass `crplan check`, and a
// shortened run of the bundled suite (benchmarks/problems/) records problem and family per run,
// sharded and merged like a one-scene benchmark.
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/io/ExactDecimal.hpp"
#include "crplan/problems/ProblemManifest.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using crplan::test::runCrplan;
using crplan::test::TempDir;

namespace
{
    namespace fs = std::filesystem;

    std::string skpRows(const crplan::Shape &shape)
    {
        std::string rows;
        for (const crplan::SectionShape &s : shape)
            rows += (rows.empty() ? "" : "; ") + crplan::io::exactDecimal(s.s) + " " + crplan::io::exactDecimal(s.kappa) +
                    " " + crplan::io::exactDecimal(s.phi);
        return rows;
    }

    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
            ++n;
        return n;
    }
} // namespace

TEST(CliProblems, GenerateIsDeterministicAndEveryStartAndGoalPassesCheck)
{
    const TempDir dir;
    for (const char *robot : {"two_section", "four_section"})
    {
        const std::vector<std::string> args{"problems", "generate", "clutter", "--robot", robot, "--count", "2",
                                            "--seed", "3", "--param", "count=6", "--no-feasibility"};
        auto first = args, second = args;
        first.insert(first.end(), {"-o", dir.file(std::string("a_") + robot)});
        second.insert(second.end(), {"--out", dir.file(std::string("b_") + robot)});
        const auto a = runCrplan(first), b = runCrplan(second);
        ASSERT_EQ(a.exitCode, 0) << a.describe();
        ASSERT_EQ(b.exitCode, 0) << b.describe();
        for (const auto &entry : fs::directory_iterator(dir.file(std::string("a_") + robot)))
            EXPECT_EQ(crplan::test::readFile(entry.path()), crplan::test::readFile(fs::path(dir.file(std::string("b_") + robot)) / entry.path().filename()))
                << entry.path();
        const auto list = runCrplan({"problems", "list", dir.file(std::string("a_") + robot), "--json"});
        ASSERT_EQ(list.exitCode, 0) << list.describe();
        const nlohmann::json listed = nlohmann::json::parse(list.out);
        ASSERT_EQ(listed["problems"].size(), 2u);
        for (const auto &problem : listed["problems"])
        {
            const crplan::Scene scene = crplan::loadScene(problem["scene"].get<std::string>());
            for (const crplan::Shape *shape : {&scene.start.shape, &scene.goal.shape})
            {
                const auto check = runCrplan({"check", problem["scene"], "--skp", skpRows(*shape), "--json"});
                ASSERT_EQ(check.exitCode, 0) << check.describe();
                EXPECT_TRUE(nlohmann::json::parse(check.out)["valid"].get<bool>()) << check.out;
            }
        }
    }
    // The scan family's maps are written without OctoMap's " done." on stderr.
    for (const char *share : {"0", "1"})
    {
        const auto scan = runCrplan({"problems", "generate", "scan", "--count", "1", "--param",
                                     std::string("sensor_share=") + share, "--no-feasibility", "-o",
                                     dir.file(std::string("scan") + share)});
        ASSERT_EQ(scan.exitCode, 0) << scan.describe();
        EXPECT_EQ(scan.err, "") << share;
        EXPECT_TRUE(fs::exists(dir.file(std::string("scan") + share + "/scan_000.bt"))) << share;
    }
    const auto bad = runCrplan({"problems", "generate", "pipes", "--param", "radius_min", "-o", dir.file("bad")});
    EXPECT_EQ(bad.exitCode, 2) << bad.describe();
    EXPECT_NE(bad.err.find("--param 'radius_min': expected key=value"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir.file("bad")));
}

TEST(CliProblems, ShortenedSuiteBenchmarkRecordsProblemAndFamilyAndShards)
{
    const TempDir dir;
    // Two families of the bundled suite, the fastest planner, one run per problem.
    const std::string config = dir.write("suite.yaml",
                                         "name: suite\nproblems: [" CRPLAN_SOURCE_DIR "/benchmarks/problems/pipes, " CRPLAN_SOURCE_DIR
                                         "/benchmarks/problems/shelf]\nruns: 1\ntime_limit: 0.2\nplanners:\n  - {planner: RRTConnect}\n");
    const auto whole = runCrplan({"benchmark", config, "--out", dir.file("whole")});
    ASSERT_EQ(whole.exitCode, 0) << whole.describe();
    const std::string log = crplan::test::readFile(dir.file("whole/suite.log"));
    EXPECT_EQ(count(log, "; pipes_"), 10u) << log.substr(0, 3000);
    EXPECT_EQ(count(log, "; shelf_"), 10u);
    const std::string md = crplan::test::readFile(dir.file("whole/suite.families.md"));
    EXPECT_NE(md.find("## pipes (10 problems)"), std::string::npos) << md;
    EXPECT_NE(md.find("## shelf (10 problems)"), std::string::npos) << md;
    for (const char *file : {"suite.family-pipes.png", "suite.family-shelf.pdf", "suite.html"})
        EXPECT_TRUE(fs::exists(dir.file(std::string("whole/") + file))) << file;
    // Sharded across the problems, then merged: the same runs.
    for (const char *shard : {"1/2", "2/2"})
    {
        const auto part = runCrplan({"benchmark", config, "--out", dir.file("sharded"), "--shard", shard});
        ASSERT_EQ(part.exitCode, 0) << part.describe();
    }
    const auto merged = runCrplan({"benchmark", config, "--out", dir.file("sharded"), "--merge", "2"});
    ASSERT_EQ(merged.exitCode, 0) << merged.describe();
    const std::string mergedLog = crplan::test::readFile(dir.file("sharded/suite.log"));
    EXPECT_EQ(count(mergedLog, "; pipes_"), 10u);
    EXPECT_EQ(count(mergedLog, "; shelf_"), 10u);
    EXPECT_EQ(crplan::test::readFile(dir.file("sharded/suite.families.md")).substr(0, 40), md.substr(0, 40));
    // `scene` and `problems` together is refused.
    const std::string both = dir.write("both.yaml", "name: both\nscene: suite.yaml\nproblems: " CRPLAN_SOURCE_DIR
                                                    "/benchmarks/problems/pipes\nplanners: [{planner: RRT}]\n");
    const auto refused = runCrplan({"benchmark", both, "--out", dir.file("both")});
    EXPECT_EQ(refused.exitCode, 2) << refused.describe();
    EXPECT_NE(refused.err.find("either `scene`"), std::string::npos) << refused.err;
}
