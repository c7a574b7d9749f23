// The thesis experiment (ThesisExperiment.hpp, docs/experiment.md): its 64 weight vectors and the sweep
// runner; `crplan thesis-sweep` is tested in tests/cli/test_cli_thesis_sweep.cpp.
#include "InputErrors.hpp"

#include "crplan/experiment/ThesisExperiment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

using namespace crplan;

TEST(ThesisSweepWeights, AreTheSixtyFourUnitVectorsOfTheFirstOctant)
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

TEST(ThesisSweepWeights, FollowTheSevenByNineGrid)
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

TEST(ThesisSweep, SafetyMarginOverridesTheSceneAndEndsTheGrazing)
{
    // Default mode, planar: weight 0 keeps away from the pipe, weight 3 slides along it at a
    // numerically zero clearance (benchmarks/thesis/RESULTS.md, margin 0).
    SweepSettings settings;
    settings.weights = {0, 3};
    settings.threads = 1;
    EXPECT_EQ(sweepSafetyMargin(settings), 0.0);
    const SweepResult unset = runThesisSweep(settings);
    settings.safetyMargin = 0.0;
    const SweepResult zero = runThesisSweep(settings);
    ASSERT_EQ(unset.runs.size(), 2u);
    ASSERT_EQ(zero.runs.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k)
    {
        // Margin 0 is the thesis' definition: the same runs as without the key.
        EXPECT_EQ(zero.runs[k].statesLeg1, unset.runs[k].statesLeg1);
        EXPECT_EQ(zero.runs[k].statesLeg2, unset.runs[k].statesLeg2);
        EXPECT_EQ(zero.runs[k].measures.eta1, unset.runs[k].measures.eta1);
        EXPECT_EQ(zero.runs[k].minClearance, unset.runs[k].minClearance);
        EXPECT_TRUE(zero.runs[k].valid()) << zero.runs[k].invalidReason;
    }
    // RESULTS.md's default/planar-eq49-obs1 row of weight 0: 40 + 46 configurations.
    EXPECT_EQ(zero.runs[0].statesLeg1, 40u);
    EXPECT_EQ(zero.runs[0].statesLeg2, 46u);
    // Run 1 comes within a chord's sagitta of the pipe: the conservative body keeps that much
    // (docs/kinematics.md §3), so it no longer touches at margin 0, but nearly.
    EXPECT_GT(zero.runs[0].minClearance, 0.01);
    EXPECT_LT(zero.runs[1].minClearance, 0.01);

    settings.safetyMargin = 0.5;
    EXPECT_EQ(sweepSafetyMargin(settings), 0.5);
    const SweepResult margined = runThesisSweep(settings);
    ASSERT_EQ(margined.runs.size(), 2u);
    for (const SweepRun &run : margined.runs)
    {
        // Every state of every walk (valid or not) was checked against the margin, and re-validated.
        EXPECT_GT(run.minClearance, 0.5) << "weight " << run.index;
        EXPECT_TRUE(run.revalidated) << run.invalidReason;
    }
    EXPECT_EQ(margined.grazingCount(), 0u);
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
    rejected([](SweepSettings &s) { s.safetyMargin = -0.5; }, {"safety margin", "-0.5"});
    rejected([](SweepSettings &s) { s.safetyMargin = std::nan(""); }, {"safety margin"});
    // The straight start clears the pipe by 17 only.
    rejected([](SweepSettings &s) { s.safetyMargin = 20.0; }, {"start", "safety_margin 20 cm"});
    EXPECT_THROW(parseThesisExperiment("planer"), InputError);
}
