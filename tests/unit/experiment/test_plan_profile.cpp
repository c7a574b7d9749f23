// The plan profile (issue #27): its runs plan as planScene does, its phases partition each run's
// time, its check counts are the ones re-validation must make, and its quantiles are nearest ranks.
#include "crplan/experiment/PlanProfile.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <ompl/util/RandomNumbers.h>

#include <numeric>

using namespace crplan;

namespace
{
    PlanProfile pipeProfile(unsigned runs, std::uint64_t seed)
    {
        ompl::RNG::setSeed(seed); // late (other tests made RNGs): still the seed of every RNG made after
        PlanProfileSettings settings;
        settings.request.planner = "RRTConnect";
        settings.runs = runs;
        return profilePlan(loadScene(bundledFile("octarm6_pipe.yaml")), settings);
    }

    double phaseSum(const PlanPhases &p)
    {
        return p.setup + p.goalSampling + p.stateChecks + p.motionChecks + p.search + p.simplification +
               p.revalidation + p.other;
    }
} // namespace

TEST(PlanProfile, PhasesPartitionEachRunAndRevalidationChecksThePath)
{
    const PlanProfile profile = pipeProfile(4, 11);
    EXPECT_EQ(profile.planner, "RRTConnect");
    ASSERT_EQ(profile.runs.size(), 4u);
    EXPECT_EQ(profile.successRate(), 1.0);
    for (const ProfiledPlan &run : profile.runs)
    {
        EXPECT_EQ(run.status, PlanStatus::Exact);
        EXPECT_TRUE(run.valid);
        ASSERT_GE(run.states, 2u);
        const PlanPhases &p = run.phases;
        for (double phase : {p.setup, p.goalSampling, p.stateChecks, p.motionChecks, p.search, p.simplification,
                             p.revalidation, p.other})
            EXPECT_GE(phase, 0.0);
        // Integer nanoseconds underneath: the phases add up to the total but for rounding to seconds.
        EXPECT_NEAR(phaseSum(p), run.total, 1e-12);
        EXPECT_GT(p.setup, 0.0);
        EXPECT_GT(p.motionChecks, 0.0); // RRTConnect connects its trees by motions
        // Re-validation checks every state once and asks about every motion between two once (the
        // motion validator answers most from its memo: the simplifier certified them).
        EXPECT_EQ(run.revalidation.stateChecks, run.states);
        EXPECT_EQ(run.revalidation.motionChecks, run.states - 1);
        EXPECT_EQ(run.revalidation.goalSamples, 0u);
        EXPECT_GE(run.revalidation.evaluations, run.states);
        EXPECT_GE(run.solve.goalSamples, 1u); // the reference search at least
        EXPECT_GE(run.solve.motionChecks, 1u);
    }
}

TEST(PlanProfile, TheSameSeedGivesTheSameRunsWhateverTheClockSays)
{
    const PlanProfile a = pipeProfile(3, 5), b = pipeProfile(3, 5);
    ASSERT_EQ(a.runs.size(), b.runs.size());
    for (std::size_t i = 0; i < a.runs.size(); ++i)
    {
        EXPECT_EQ(a.runs[i].states, b.runs[i].states) << i;
        EXPECT_EQ(a.runs[i].iterations, b.runs[i].iterations) << i;
        EXPECT_EQ(a.runs[i].solve.evaluations, b.runs[i].solve.evaluations) << i;
        EXPECT_EQ(a.runs[i].simplification.evaluations, b.runs[i].simplification.evaluations) << i;
    }
}

TEST(PlanProfile, JsonHasEveryRunAndTheQuantilesOfItsTotals)
{
    const PlanProfile profile = pipeProfile(3, 2);
    const auto json = nlohmann::json::parse(planProfileJson(profile));
    EXPECT_EQ(json.at("runs"), 3);
    ASSERT_EQ(json.at("per_run").size(), 3u);
    std::vector<double> totals;
    for (const ProfiledPlan &run : profile.runs)
        totals.push_back(1e3 * run.total);
    std::sort(totals.begin(), totals.end());
    EXPECT_DOUBLE_EQ(json.at("median_ms").get<double>(), totals[1]);
    EXPECT_DOUBLE_EQ(json.at("p95_ms").get<double>(), totals[2]);
    for (const char *phase : {"setup", "goal_sampling", "state_checks", "motion_checks", "search", "simplification",
                              "revalidation", "other"})
        EXPECT_GE(json.at("phases").at(phase).at("mean_ms").get<double>(), 0.0) << phase;
}

TEST(PlanProfile, NearestRankQuantiles)
{
    std::vector<double> twenty(20);
    std::iota(twenty.begin(), twenty.end(), 1.0);
    std::reverse(twenty.begin(), twenty.end());
    EXPECT_EQ(nearestRank(twenty, 0.95), 19.0);
    EXPECT_EQ(nearestRank(twenty, 0.5), 10.0);
    EXPECT_EQ(nearestRank(twenty, 1.0), 20.0);
    EXPECT_EQ(nearestRank({3.0, 1.0, 2.0}, 0.5), 2.0);
    EXPECT_EQ(nearestRank({7.0}, 0.01), 7.0);
    EXPECT_THROW(nearestRank({}, 0.5), InputError);
    EXPECT_THROW(nearestRank({1.0}, 0.0), InputError);
}

TEST(PlanProfile, NoRunsOrAnUnknownPlannerIsBadInput)
{
    const Scene scene = loadScene(bundledFile("octarm6_pipe.yaml"));
    PlanProfileSettings settings;
    settings.request.planner = "RRTConnect";
    settings.runs = 0;
    EXPECT_THROW(profilePlan(scene, settings), InputError);
    settings.runs = 1;
    settings.request.planner = "RRTWarp";
    EXPECT_THROW(profilePlan(scene, settings), InputError);
}
