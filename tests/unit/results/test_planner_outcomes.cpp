// A benchmark's recorded runs as chart data and the stdout summary (PlannerOutcomes.hpp), from runs made
// by hand: crashed runs apart from the solved ones, and the summary's medians.
#include "crplan/results/PlannerOutcomes.hpp"

#include <gtest/gtest.h>
#include <ompl/base/PlannerStatus.h>

using namespace crplan;

TEST(PlannerOutcomes, CrashedRunsCountApartFromTheSolvedOnes)
{
    // OMPL's "status ENUM" values (PlannerStatus): 4 TIMEOUT, 6 EXACT_SOLUTION, 7 CRASH.
    ASSERT_EQ(int(ompl::base::PlannerStatus::CRASH), 7);
    using Run = ompl::tools::Benchmark::RunProperties;
    const auto run = [](const std::string &status, bool solved, double time, double eta1) {
        Run r{{"solved BOOLEAN", solved ? "1" : "0"}, {"time REAL", std::to_string(time)},
              {"eta1 REAL", std::to_string(eta1)}};
        if (!status.empty())
            r["status ENUM"] = status;
        return r;
    };
    ompl::tools::Benchmark::CompleteExperiment experiment;
    experiment.planners.resize(2);
    experiment.planners[0].name = "geometric_RRT";
    // Solved, timed out, crashed, crashed after finding a path (cancelled: not a solve), solved
    // without a recorded status.
    experiment.planners[0].runs = {run("6", true, 0.25, 80.0), run("4", false, 1.0, 0.0), run("7", false, 1.3, 0.0),
                                   run("7", true, 1.4, 95.0), run("", true, 0.5, 85.0)};
    experiment.planners[1].name = "geometric_PRM";
    experiment.planners[1].runs = {run("4", false, 1.0, 0.0)};

    const auto outcomes = plannerOutcomes(experiment);
    ASSERT_EQ(outcomes.size(), 2u);
    EXPECT_EQ(outcomes[0].planner, "RRT");
    EXPECT_EQ(outcomes[0].runs, 5u);
    EXPECT_EQ(outcomes[0].crashed, 2u);
    EXPECT_EQ(outcomes[0].solved, 2u);
    EXPECT_EQ(outcomes[0].solveTimes, (std::vector<double>{0.25, 0.5}));
    EXPECT_EQ(outcomes[0].measures[0].second, (std::vector<double>{80.0, 85.0}));
    EXPECT_EQ(outcomes[1].crashed, 0u);
    EXPECT_EQ(outcomes[1].solved, 0u);
}

TEST(PlannerOutcomes, TheSummaryCountsSolvedAndCrashedRunsWithTheMedianTime)
{
    std::vector<PlannerOutcome> outcomes(3);
    outcomes[0] = {"RRT", 4, 3, 1, {0.5, 0.125, 0.25}, {}};
    outcomes[1] = {"PRM", 2, 0, 0, {}, {}};
    outcomes[2] = {"EST", 2, 2, 0, {0.5, 1.5}, {}};
    EXPECT_EQ(outcomeSummary(outcomes), "RRT: 3/4 solved, 1 crashed, median time 0.25 s\n"
                                        "PRM: 0/2 solved\n"
                                        "EST: 2/2 solved, median time 1 s\n");
}
