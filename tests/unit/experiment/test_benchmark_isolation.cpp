// Benchmarks that survive their planners (BenchmarkRun.hpp): a planner that crashes, hangs, eats memory
// or throws is recorded with OMPL's matching status and the benchmark goes on; an interruption keeps
// the finished runs; a resumed journal and merged shards give the runs of one uninterrupted run.
#include "Files.hpp"
#include "InputErrors.hpp"
#include "Randomized.hpp"

#include "crplan/base/ShapeStateSpace.hpp"
#include "crplan/experiment/BenchmarkRun.hpp"
#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

using namespace crplan;
using crplan::test::TempDir;
using Status = ompl::base::PlannerStatus;

namespace
{
    /// A planner that misbehaves in solve() the way its name says: "segfault", "hang" (ignores the
    /// termination condition), "hog" (memory until killed), "throw" or "sigterm".
    class MisbehavingPlanner : public ompl::base::Planner
    {
    public:
        MisbehavingPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &how)
            : ompl::base::Planner(si, how)
            , how_(how)
        {
        }

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &) override
        {
            if (how_ == "segfault")
                std::raise(SIGSEGV);
            if (how_ == "sigterm")
                std::raise(SIGTERM);
            if (how_ == "throw")
                throw std::runtime_error("planner failure");
            std::vector<std::vector<char>> blocks;
            for (volatile bool forever = true; forever;)
                if (how_ == "hog")
                {
                    blocks.emplace_back(8 << 20);
                    std::memset(blocks.back().data(), 1, blocks.back().size());
                }
            return ompl::base::PlannerStatus::ABORT;
        }

    private:
        std::string how_;
    };

    /// Samples the problem's goal once and reports the sample's first arc length as a planner data
    /// property ("goal s REAL"), which OMPL's benchmark records per run.
    class GoalSamplingPlanner : public ompl::base::Planner
    {
    public:
        explicit GoalSamplingPlanner(const ompl::base::SpaceInformationPtr &si)
            : ompl::base::Planner(si, "goal_sampler")
        {
        }

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &) override
        {
            ompl::base::ScopedState<> state(si_);
            pdef_->getGoal()->as<ompl::base::GoalSampleableRegion>()->sampleGoal(state.get());
            firstArc_ = si_->getStateSpace()->as<ShapeStateSpace>()->toShape(state.get())[0].s;
            return ompl::base::PlannerStatus::TIMEOUT;
        }

        void getPlannerData(ompl::base::PlannerData &data) const override
        {
            std::ostringstream text;
            text.precision(17);
            text << firstArc_;
            data.properties["goal s REAL"] = text.str();
        }

    private:
        double firstArc_{0.0};
    };

    ompl::base::PlannerPtr makeTestPlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
    {
        if (name == "goal_sampler")
            return std::make_shared<GoalSamplingPlanner>(si);
        for (const char *how : {"segfault", "hang", "hog", "throw", "sigterm"})
            if (name == how)
                return std::make_shared<MisbehavingPlanner>(si, name);
        return makePlanner(name, si);
    }

    BenchmarkConfig config(const TempDir &dir, const std::string &planners, unsigned runs, const std::string &extra = "")
    {
        return loadBenchmarkConfig(dir.write("bench.yaml", "name: iso\nscene: " + bundledFile("octarm6_pipe.yaml") +
                                                              "\nplanners: [" + planners + "]\nruns: " +
                                                              std::to_string(runs) + "\ntime_limit: 0.2\nseed: 3\n" +
                                                              extra));
    }

    BenchmarkResult run(const TempDir &dir, const BenchmarkConfig &c, Shard shard = {},
                        RunJournal::Mode mode = RunJournal::Mode::Create, const ProgressReport &progress = {})
    {
        return runBenchmark(c, shard, dir.file(outputStem(c, shard) + ".journal"), mode, progress, makeTestPlanner);
    }

    const ompl::tools::Benchmark::PlannerExperiment &planner(const BenchmarkResult &r, const std::string &label)
    {
        for (const auto &p : r.experiment.planners)
            if (p.name == "geometric_" + label)
                return p;
        throw std::runtime_error("no planner " + label);
    }

    int status(const ompl::tools::Benchmark::RunProperties &run) { return std::stoi(run.at("status ENUM")); }

    /// The per-run values that do not depend on timing, for the deterministic planners used here.
    void expectSameRuns(const BenchmarkResult &a, const BenchmarkResult &b)
    {
        ASSERT_EQ(a.experiment.planners.size(), b.experiment.planners.size());
        for (std::size_t p = 0; p < a.experiment.planners.size(); ++p)
        {
            const auto &runsA = a.experiment.planners[p].runs, &runsB = b.experiment.planners[p].runs;
            EXPECT_EQ(a.experiment.planners[p].name, b.experiment.planners[p].name);
            ASSERT_EQ(runsA.size(), runsB.size());
            for (std::size_t r = 0; r < runsA.size(); ++r)
                for (const char *key : {"solved BOOLEAN", "status ENUM", "solution length REAL", "eta1 REAL",
                                        "collision checks INTEGER", "graph states INTEGER"})
                {
                    SCOPED_TRACE(a.experiment.planners[p].name + " run " + std::to_string(r) + " " + key);
                    ASSERT_EQ(runsA[r].count(key), runsB[r].count(key));
                    if (runsA[r].count(key) != 0)
                        EXPECT_EQ(runsA[r].at(key), runsB[r].at(key));
                }
        }
    }

    const char *deterministic = "{planner: RRTConnect}, {planner: greedy_potential, label: greedy, "
                                "parameters: {max_iterations: 3}}";
} // namespace

TEST(BenchmarkIsolation, MisbehavingPlannersAreRecordedAndTheRestRuns)
{
    const TempDir dir;
    const BenchmarkConfig c = config(dir, "{planner: segfault}, {planner: hang}, {planner: hog}, {planner: throw}, "
                                          "{planner: RRTConnect}",
                                     2, "memory_limit: 64\n");
    std::vector<RunReport> reports;
    const BenchmarkResult r = run(dir, c, {}, RunJournal::Mode::Create, [&](const RunReport &rr) { reports.push_back(rr); });

    for (const auto &run : planner(r, "segfault").runs)
    {
        EXPECT_EQ(status(run), Status::CRASH);
        if (test::sanitized()) // ASan catches the segfault, reports it and exits 1
            EXPECT_NE(run.at("exit status INTEGER"), "0");
        else
            EXPECT_EQ(run.at("signal INTEGER"), std::to_string(SIGSEGV));
        EXPECT_EQ(run.at("solved BOOLEAN"), "0");
        EXPECT_EQ(run.count("killed BOOLEAN"), 0u);
    }
    for (const auto &run : planner(r, "hang").runs)
    {
        EXPECT_EQ(status(run), Status::TIMEOUT);
        EXPECT_EQ(run.at("killed BOOLEAN"), "1");
        const double time = std::stod(run.at("time REAL"));
        EXPECT_GE(time, 1.25 * 0.2 + 2.0); // the watchdog's allowance
        EXPECT_LT(time, 1.25 * 0.2 + 2.0 + 3.0); // and then killed promptly (generous for a loaded machine)
    }
    for (const auto &run : planner(r, "hog").runs)
    {
        EXPECT_EQ(status(run), Status::ABORT);
        EXPECT_EQ(run.at("killed BOOLEAN"), "1");
        EXPECT_GT(std::stod(run.at("memory REAL")), 64.0);
    }
    // OMPL's benchmark catches a planner's runtime_error itself: the run is recorded as it ended.
    for (const auto &run : planner(r, "throw").runs)
        EXPECT_EQ(run.at("solved BOOLEAN"), "0");
    for (const auto &run : planner(r, "RRTConnect").runs)
        EXPECT_EQ(run.at("solved BOOLEAN"), "1");

    ASSERT_EQ(reports.size(), 10u);
    EXPECT_EQ(reports[0].crashes, 1u);
    EXPECT_EQ(reports[1].crashes, 2u);
    EXPECT_EQ(reports.back().crashes, 2u);
    EXPECT_EQ(reports.back().done, 10u);
    EXPECT_EQ(reports.back().total, 10u);
    EXPECT_GE(reports[3].eta, 0.0);
    EXPECT_EQ(reports.back().eta, 0.0);
    EXPECT_TRUE(reports[2].killed);
    EXPECT_NE(r.log.find("signal INTEGER\n"), std::string::npos);
}

TEST(BenchmarkIsolation, AnInterruptionKeepsTheFinishedRunsAndResumeCompletesThem)
{
    const TempDir dir;
    const BenchmarkConfig c = config(dir, std::string(deterministic) + ", {planner: sigterm}", 2);
    const std::string journal = dir.file("iso.journal");
    try
    {
        run(dir, c);
        ADD_FAILURE() << "no BenchmarkInterrupted";
    }
    catch (const BenchmarkInterrupted &e)
    {
        EXPECT_EQ(e.signal(), SIGTERM);
        EXPECT_NE(std::string(e.what()).find(journal), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
    }
    EXPECT_EQ(readJournal(journal, journalPlan(c, {})).records.size(), 4u); // both runs of the first two
}

TEST(BenchmarkIsolation, AResumedJournalGivesTheRunsOfAnUninterruptedRun)
{
    const TempDir whole, part;
    const BenchmarkConfig c = config(whole, deterministic, 3);
    const BenchmarkResult uninterrupted = run(whole, c);

    // The first three finished runs and half of the fourth, as a kill mid-write leaves them.
    std::ifstream in(whole.file("iso.journal"));
    std::string text, line;
    for (int k = 0; k < 4 && std::getline(in, line); ++k)
        text += line + "\n";
    std::getline(in, line);
    part.write("iso.journal", text + line.substr(0, line.size() / 2));

    std::vector<RunReport> reports;
    const BenchmarkResult resumed =
        run(part, c, {}, RunJournal::Mode::Resume, [&](const RunReport &r) { reports.push_back(r); });
    ASSERT_EQ(reports.size(), 3u); // only the missing runs ran
    EXPECT_EQ(reports.front().done, 4u);
    expectSameRuns(uninterrupted, resumed);
    test::expectInputError([&] { run(part, c); }, {"iso.journal", "--resume"});
}

TEST(BenchmarkIsolation, MergedShardsGiveTheRunsOfOneRun)
{
    const TempDir dir;
    const BenchmarkConfig c = config(dir, deterministic, 3);
    const BenchmarkResult one = run(dir, c);
    const auto journalOf = [&](Shard s) { return dir.file(outputStem(c, s) + ".journal"); };
    run(dir, c, {1, 2});
    test::expectInputError([&] { mergeBenchmark(c, 2, journalOf, makeTestPlanner); },
                           {"iso.shard2-of-2.journal", "no such"});
    run(dir, c, {2, 2});
    const BenchmarkResult merged = mergeBenchmark(c, 2, journalOf, makeTestPlanner);
    expectSameRuns(one, merged);
    EXPECT_EQ(merged.experiment.runCount, 3u);
    EXPECT_EQ(merged.experiment.parameters.at("shards INTEGER"), "2");
    EXPECT_EQ(one.experiment.parameters.at("shards INTEGER"), "1");
    test::expectInputError([&] { mergeBenchmark(c, 3, journalOf, makeTestPlanner); }, {"iso.shard1-of-3.journal"});
}

// Each run draws its goal samples from its own seed: the goal is made anew in the run's child (a goal
// made once in the parent gave every run the same goal samples; FMT and BFMT then failed together).
TEST(BenchmarkIsolation, EachRunSamplesTheGoalFromItsOwnSeed)
{
    const TempDir dir;
    const BenchmarkConfig c = config(dir, "{planner: goal_sampler}", 4);
    const BenchmarkResult whole = run(dir, c);
    const auto &runs = planner(whole, "goal_sampler").runs;
    std::set<std::string> samples;
    for (const auto &r : runs)
        samples.insert(r.at("goal s REAL"));
    EXPECT_EQ(samples.size(), 4u);
    const TempDir again;
    const BenchmarkResult shard = run(again, config(again, "{planner: goal_sampler}", 4), {2, 2});
    const auto &repeated = planner(shard, "goal_sampler").runs;
    ASSERT_EQ(repeated.size(), 2u);
    EXPECT_EQ(repeated[0].at("goal s REAL"), runs[2].at("goal s REAL")); // run 2, in a shard of its own
}
