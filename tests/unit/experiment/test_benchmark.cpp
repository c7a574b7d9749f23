// OMPL benchmarks as `crplan benchmark` runs them (BenchmarkConfig.hpp, BenchmarkRun.hpp): strict config
// loading, shards, the OMPL log (version, extra properties), its Planner Arena database (planners × runs
// rows), sharded runs merging to the same counts, and the outcomes charted from its runs
// (tests/unit/results has hand-made runs; tests/cli has the command). How runs in child processes end
// (crashes, hangs, memory, interruptions) and resuming and merging journals are in
// test_benchmark_isolation.cpp.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "InputErrors.hpp"

#include "crplan/results/PlannerOutcomes.hpp"
#include "crplan/experiment/BenchmarkRun.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/planners/PlannerRegistry.hpp"

#include <gtest/gtest.h>
#include <ompl/base/PlannerStatus.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace crplan;
using crplan::test::TempDir;

namespace
{
    const std::string pipeScene = bundledFile("octarm6_pipe.yaml");

    /// 2 planners × 2 runs × 0.2 s on the pipe scene, start → goal; `extra` lines are appended.
    std::string cheapConfig(const std::string &extra = "")
    {
        return "name: cheap\nscene: " + pipeScene +
               "\nplanners:\n"
               "  - {planner: RRTConnect, parameters: {range: 0}}\n"
               "  - {planner: greedy_potential, label: greedy, parameters: {max_iterations: 3}}\n"
               "runs: 2\ntime_limit: 0.2\nseed: 7\n" +
               extra;
    }

    BenchmarkConfig loadText(const TempDir &dir, const std::string &text)
    {
        return loadBenchmarkConfig(dir.write("bench.yaml", text));
    }

    /// The benchmark (or shard) run into a new journal in `dir`.
    BenchmarkResult runInto(const TempDir &dir, const BenchmarkConfig &config, Shard shard = {})
    {
        return runBenchmark(config, shard, dir.file(outputStem(config, shard) + ".journal"), RunJournal::Mode::Create);
    }

    std::string statisticsTool() { return test::runCommand({"sh", "-c", "command -v ompl_benchmark_statistics"}).out; }

    /// Rows of the `runs` table per planner name, "name=count;…", read with python3's sqlite3.
    std::string runCounts(const std::string &db)
    {
        const auto r = test::runCommand(
            {"python3", "-c",
             "import sqlite3, sys\n"
             "c = sqlite3.connect(sys.argv[1])\n"
             "rows = c.execute('SELECT p.name, count(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
             "GROUP BY p.name ORDER BY p.name').fetchall()\n"
             "print(';'.join('%s=%d' % row for row in rows))",
             db});
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        return r.out;
    }

    void buildDatabase(const std::string &db, const std::vector<std::string> &logs)
    {
        std::vector<std::string> argv{"ompl_benchmark_statistics", "-d", db};
        argv.insert(argv.end(), logs.begin(), logs.end());
        const auto r = test::runCommand(argv);
        ASSERT_EQ(r.exitCode, 0) << r.describe();
    }

    /// One unsharded run of the cheap config, shared by the tests that only read it.
    class BenchmarkLog : public ::testing::Test
    {
    protected:
        static void SetUpTestSuite()
        {
            dir_ = new TempDir;
            result_ = new BenchmarkResult(runInto(*dir_, loadText(*dir_, cheapConfig())));
        }
        static void TearDownTestSuite()
        {
            delete result_;
            delete dir_;
        }
        static TempDir *dir_;
        static BenchmarkResult *result_;
    };
    TempDir *BenchmarkLog::dir_ = nullptr;
    BenchmarkResult *BenchmarkLog::result_ = nullptr;
} // namespace

TEST(BenchmarkConfig, ReadsEveryKey)
{
    const TempDir dir;
    std::filesystem::copy_file(pipeScene, dir.file("scene.yaml"));
    std::filesystem::copy(std::filesystem::path(pipeScene).parent_path() / "robots", dir.file("robots"),
                          std::filesystem::copy_options::recursive);
    const auto c = loadText(dir, "name: full\nscene: scene.yaml\nleg: waypoints[0]\n"
                                 "planners: [{planner: RRTstar, label: star, parameters: {range: 5, goal_bias: 0.1}}]\n"
                                 "runs: 3\ntime_limit: 0.5\nmemory_limit: 512\nseed: 42\n"
                                 "objective: workspace_length\nsimplify: true\n");
    EXPECT_EQ(c.name, "full");
    EXPECT_EQ(c.scene, std::filesystem::path(dir.file("scene.yaml")).lexically_normal().string());
    EXPECT_EQ(c.leg, "waypoints[0]");
    ASSERT_EQ(c.planners.size(), 1u);
    EXPECT_EQ(c.planners[0].planner, "RRTstar");
    EXPECT_EQ(c.planners[0].label, "star");
    EXPECT_EQ(c.planners[0].parameters, (std::map<std::string, std::string>{{"range", "5"}, {"goal_bias", "0.1"}}));
    EXPECT_EQ(c.runs, 3u);
    EXPECT_DOUBLE_EQ(c.timeLimit, 0.5);
    EXPECT_DOUBLE_EQ(c.memoryLimit, 512.0);
    EXPECT_EQ(c.seed, 42u);
    EXPECT_EQ(c.objective, PathObjective::WorkspaceLength);
    EXPECT_TRUE(c.simplify);
    EXPECT_EQ(loadText(dir, cheapConfig()).planners[0].label, "RRTConnect"); // label defaults to the name
}

TEST(BenchmarkConfig, BadFilesNameTheKeyAndValue)
{
    const TempDir dir;
    const std::string base = "name: x\nscene: " + pipeScene + "\nplanners: [{planner: RRT}]\n";
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {base + "runz: 3\n", {"unknown key 'runz'"}},
        {base + "runs: 0\n", {"runs", "'0'"}},
        {base + "runs: many\n", {"runs", "many"}},
        {base + "time_limit: .nan\n", {"time_limit", "NaN"}},
        {base + "time_limit: -1\n", {"time_limit", "-1"}},
        {base + "time_limit: 1e10\n", {"time_limit", "a year at most"}}, // issue #18 row 16: OMPL's deadline overflows
        {base + "memory_limit: 0\n", {"memory_limit", "0"}},
        {base + "seed: 0\n", {"seed", "0"}},
        {base + "objective: fastest\n", {"objective", "'fastest'", "workspace_length"}},
        {base + "leg: somewhere\n", {"leg", "somewhere"}},
        {base + "leg: 'waypoints[99999999999999999999]'\n", {"leg", "99999999999999999999", "9 digits"}},
        {base + "simplify: maybe\n", {"simplify", "maybe"}},
        {"name: x\nscene: nowhere.yaml\nplanners: [{planner: RRT}]\n", {"scene", "nowhere.yaml"}},
        {"name: a/b\nscene: " + pipeScene + "\nplanners: [{planner: RRT}]\n", {"name", "a/b"}},
        {"name: x\nscene: " + pipeScene + "\nplanners: []\n", {"planners", "at least one"}},
        {"name: x\nscene: " + pipeScene + "\nplanners: [{planner: RRT}, {planner: RRT}]\n",
         {"planners[1]", "label 'RRT'", "planners[0]"}},
        {"name: x\nscene: " + pipeScene + "\nplanners: [{planner: RRT, parameters: {range: .nan}}]\n",
         {"planners[0].parameters.range", "NaN"}},
        {"name: x\nscene: " + pipeScene + "\nplanners: [{planer: RRT}]\n", {"planners[0]", "'planer'"}},
    };
    for (const auto &[text, parts] : cases)
    {
        SCOPED_TRACE(text);
        std::string message;
        try
        {
            loadText(dir, text);
        }
        catch (const InputError &e)
        {
            message = e.what();
        }
        ASSERT_FALSE(message.empty()) << "no InputError";
        EXPECT_NE(message.find("bench.yaml"), std::string::npos) << message;
        for (const std::string &part : parts)
            EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' missing in: " << message;
    }
}

TEST(BenchmarkConfig, UnknownPlannersParametersAndLegsFailBeforeAnyRun)
{
    const TempDir dir;
    const std::string head = "name: x\nscene: " + pipeScene + "\nruns: 1\ntime_limit: 0.1\n";
    test::expectInputError([&] { runInto(dir, loadText(dir, head + "planners: [{planner: RRT}, {planner: RTT}]\n")); },
                           {"bench.yaml: planners[1]", "'RTT'"});
    test::expectInputError(
        [&] { runInto(dir, loadText(dir, head + "planners: [{planner: RRT, parameters: {rnage: 1}}]\n")); },
        {"bench.yaml: planners[0]", "'rnage'", "range"});
    // Issue #18 rows 1 and 4: the parameter layer of `crplan plan --set` checks configs too.
    test::expectInputError(
        [&]
        {
            runInto(dir,
                    loadText(dir, head + "planners: [{planner: RRT, parameters: {intermediate_states: banana}}]\n"));
        },
        {"bench.yaml: planners[0]", "intermediate_states = 'banana'", "0, 1, true or false"});
    test::expectInputError(
        [&] { runInto(dir, loadText(dir, head + "planners: [{planner: SST, parameters: {range: -1}}]\n")); },
        {"bench.yaml: planners[0]", "range = '-1'", "[0.1, 100]"});
    test::expectInputError(
        [&] { runInto(dir, loadText(dir, head + "leg: waypoints[5]\nplanners: [{planner: RRT}]\n")); },
        {"bench.yaml: leg", "waypoints[5]"});
}

TEST(BenchmarkShards, ParseKOfN)
{
    EXPECT_EQ(parseShard("2/3").index, 2u);
    EXPECT_EQ(parseShard("2/3").count, 3u);
    for (const char *bad : {"0/2", "3/2", "1", "a/b", "1/0", "-1/2", "1/2/3", ""})
        test::expectInputError([&] { parseShard(bad); }, {"--shard", std::string("'") + bad + "'"});
}

TEST(BenchmarkShards, SlicesCoverEveryRunOnceInOrder)
{
    for (unsigned runs = 1; runs <= 9; ++runs)
        for (unsigned n = 1; n <= runs; ++n)
        {
            unsigned next = 0;
            for (unsigned k = 1; k <= n; ++k)
            {
                const RunRange range = shardRuns(runs, {k, n});
                EXPECT_EQ(range.first, next) << runs << " runs, shard " << k << "/" << n;
                EXPECT_GE(range.count, runs / n);
                EXPECT_LE(range.count, runs / n + 1);
                next += range.count;
            }
            EXPECT_EQ(next, runs);
        }
    test::expectInputError([] { shardRuns(2, {3, 3}); }, {"3/3", "2 run"});
}

TEST(BenchmarkShards, StemsAndSeeds)
{
    BenchmarkConfig c;
    c.name = "pipe";
    EXPECT_EQ(outputStem(c, {}), "pipe");
    EXPECT_EQ(outputStem(c, {2, 4}), "pipe.shard2-of-4");
    EXPECT_EQ(runSeed(7, 3), 10u);
    EXPECT_EQ(runSeed(4294967295u, 1), 1u); // wraps past OMPL's forbidden 0
}

TEST_F(BenchmarkLog, FirstLineCarriesTheRealOmplVersion)
{
    const std::string &log = result_->log;
    EXPECT_EQ(log.substr(0, log.find('\n')), "OMPL version 1.5.2");
}

TEST_F(BenchmarkLog, EveryRunHasTheExtraProperties)
{
    const auto &planners = result_->experiment.planners;
    ASSERT_EQ(planners.size(), 2u);
    EXPECT_EQ(planners[0].name, "geometric_RRTConnect");
    EXPECT_EQ(planners[1].name, "geometric_greedy");
    for (const auto &planner : planners)
    {
        ASSERT_EQ(planner.runs.size(), 2u) << planner.name;
        for (const auto &run : planner.runs)
        {
            EXPECT_GT(std::stoul(run.at("collision checks INTEGER")), 0u) << planner.name;
            if (run.count("solution length REAL") == 0)
                continue;
            for (int k = 1; k <= 6; ++k)
                EXPECT_GE(std::stod(run.at("eta" + std::to_string(k) + " REAL")), 0.0) << planner.name;
            EXPECT_GT(std::stod(run.at("eta1 REAL")), 0.0) << planner.name;
        }
    }
    for (const auto &run : planners[1].runs)
        EXPECT_GT(std::stoul(run.at("iterations INTEGER")), 0u);
    EXPECT_NE(result_->log.find("eta4 REAL\n"), std::string::npos);
    EXPECT_NE(result_->log.find("collision checks INTEGER\n"), std::string::npos);
}

TEST_F(BenchmarkLog, ParsesIntoADatabaseWithPlannersTimesRunsRows)
{
    if (statisticsTool().empty())
        GTEST_SKIP() << "ompl_benchmark_statistics (Debian ompl-demos) is not installed";
    const std::string log = dir_->write("cheap.log", result_->log), db = dir_->file("cheap.db");
    buildDatabase(db, {log});
    EXPECT_EQ(runCounts(db), "geometric_RRTConnect=2;geometric_greedy=2\n");
}

TEST(BenchmarkShards, ShardsMergeToTheCountsOfOneRun)
{
    if (statisticsTool().empty())
        GTEST_SKIP() << "ompl_benchmark_statistics (Debian ompl-demos) is not installed";
    const TempDir dir;
    const BenchmarkConfig config = loadText(dir, cheapConfig());
    std::vector<std::string> logs;
    for (unsigned k = 1; k <= 2; ++k)
        logs.push_back(dir.write(outputStem(config, {k, 2}) + ".log", runInto(dir, config, {k, 2}).log));
    buildDatabase(dir.file("merged.db"), logs);
    // An unsharded run's database has these counts (ParsesIntoADatabaseWithPlannersTimesRunsRows).
    EXPECT_EQ(runCounts(dir.file("merged.db")), "geometric_RRTConnect=2;geometric_greedy=2\n");
}

TEST(BenchmarkConfig, BundledConfigsLoadAndTheRealScenesHaveEveryPlanner)
{
    const std::filesystem::path dir = std::filesystem::path(CRPLAN_SOURCE_DIR) / "benchmarks";
    std::set<std::string> scenes;
    for (const char *name : {"ompl_pipe_all", "ompl_pipe_planar", "ompl_pipe_octomap", "ompl_rubble", "ompl_geb079"})
    {
        const BenchmarkConfig c = loadBenchmarkConfig((dir / (std::string(name) + ".yaml")).string());
        scenes.insert(std::filesystem::path(c.scene).filename().string());
        std::set<std::string> planners, catalogue;
        for (const auto &p : c.planners)
            planners.insert(p.planner);
        for (const auto &entry : plannerCatalogue())
            // The potential planners on the pipe and the real scenes (geb079, rubble), beside OMPL's.
            if (std::string(name) == "ompl_pipe_all" || std::string(name) == "ompl_rubble" ||
                std::string(name) == "ompl_geb079" || entry.name.find("potential") == std::string::npos)
                catalogue.insert(entry.name);
        EXPECT_EQ(planners, catalogue) << name;
    }
    EXPECT_EQ(scenes.size(), 5u);
}

// The reader from text (what fuzz_benchmark_config calls): the scene resolves against the directory
// given, and errors name the text's name.
TEST(BenchmarkConfig, ParsedFromTextResolvesTheSceneAgainstTheDirectoryGiven)
{
    const std::string text = "name: t\nscene: octarm6_pipe.yaml\nplanners: [{planner: RRT}]\n";
    EXPECT_EQ(parseBenchmarkConfig(text, "text.yaml", environmentsDir()).scene,
              std::filesystem::path(pipeScene).lexically_normal().string());
    test::expectInputError([&] { parseBenchmarkConfig(text, "text.yaml", CRPLAN_SOURCE_DIR); },
                           {"text.yaml: scene", "no such file", "octarm6_pipe.yaml"});
}

TEST_F(BenchmarkLog, OutcomesCountTheSolvedRunsAndTheirMeasures)
{
    const auto outcomes = plannerOutcomes(result_->experiment);
    ASSERT_EQ(outcomes.size(), 2u);
    EXPECT_EQ(outcomes[0].planner, "RRTConnect");
    EXPECT_EQ(outcomes[1].planner, "greedy");
    for (std::size_t p = 0; p < outcomes.size(); ++p)
    {
        std::size_t solved = 0;
        for (const auto &run : result_->experiment.planners[p].runs)
            solved += run.at("solved BOOLEAN") == "1";
        EXPECT_EQ(outcomes[p].runs, 2u);
        EXPECT_EQ(outcomes[p].solved, solved);
        EXPECT_EQ(outcomes[p].solveTimes.size(), solved);
        ASSERT_EQ(outcomes[p].measures.size(), 6u);
        EXPECT_EQ(outcomes[p].measures[0].first, "eta1");
        EXPECT_EQ(outcomes[p].measures[0].second.size(), solved);
    }
}
