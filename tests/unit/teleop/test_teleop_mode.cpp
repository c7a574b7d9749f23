// The single-section modes of docs/teleoperation.md §3-5 (eq. 5-15) against hand computations.
#include "InputErrors.hpp"

#include "crplan/teleop/TeleopMode.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace crplan
{
    namespace
    {
        const StepSizes thesisSteps;

        /// A bound that depends on the direction, so that position mode has to ask for the right one.
        double boundAt(double phi)
        {
            return 0.1 + 0.01 * std::cos(phi);
        }

        TEST(TeleopMode, ThesisStepSizes)
        {
            EXPECT_EQ(thesisSteps.delta, 0.0005);
            EXPECT_EQ(thesisSteps.deltaKappa, 0.0001);
            EXPECT_EQ(thesisSteps.deltaPhi, 0.001);
        }

        TEST(TeleopModePosition, DeflectionIsTheBend)
        {
            const Bend full = applyMode(TeleopMode::Position, {0.05, 1.0}, {0.6, 0.8}, thesisSteps, boundAt);
            EXPECT_NEAR(full.phi, std::atan2(0.8, 0.6), 1e-15);
            EXPECT_NEAR(full.kappa, boundAt(full.phi), 1e-15);

            const Bend part = applyMode(TeleopMode::Position, {0.05, 1.0}, {0.0, -0.3}, thesisSteps, boundAt);
            EXPECT_NEAR(part.phi, -M_PI / 2.0, 1e-15);
            EXPECT_NEAR(part.kappa, 0.3 * 0.1, 1e-15);

            // A square stick's corner counts as full deflection.
            const Bend corner = applyMode(TeleopMode::Position, {0.0, 0.0}, {1.0, 1.0}, thesisSteps, boundAt);
            EXPECT_NEAR(corner.kappa, boundAt(M_PI / 4.0), 1e-15);

            // Centred: straight, keeping the bending plane.
            const Bend centred = applyMode(TeleopMode::Position, {0.05, 1.0}, {0.0, 0.0}, thesisSteps, boundAt);
            EXPECT_EQ(centred.kappa, 0.0);
            EXPECT_EQ(centred.phi, 1.0);
        }

        TEST(TeleopModeIndependent, XChangesCurvatureYChangesAngle)
        {
            const Bend next =
                applyMode(TeleopMode::IndependentVelocity, {0.05, 0.2}, {0.5, -1.0}, thesisSteps, boundAt);
            EXPECT_NEAR(next.kappa, 0.05 + 0.5 * 0.0001, 1e-17);
            EXPECT_NEAR(next.phi, 0.2 - 0.001, 1e-15);

            // Across π the angle wraps.
            const Bend wrapped =
                applyMode(TeleopMode::IndependentVelocity, {0.05, M_PI - 0.0005}, {0.0, 1.0}, thesisSteps, boundAt);
            EXPECT_NEAR(wrapped.phi, -M_PI + 0.0005, 1e-12);
        }

        TEST(TeleopModeIndependent, BelowZeroCurvatureFlipsTheBendingPlane)
        {
            const Bend next =
                applyMode(TeleopMode::IndependentVelocity, {0.00002, 0.5}, {-1.0, 0.0}, thesisSteps, boundAt);
            EXPECT_NEAR(next.kappa, 0.00008, 1e-17);
            EXPECT_NEAR(next.phi, 0.5 - M_PI, 1e-15);
        }

        TEST(TeleopModeCoupled, StickPushesTheBendingVector)
        {
            const Bend next = applyMode(TeleopMode::CoupledVelocity, {0.01, 0.0}, {0.0, 1.0}, thesisSteps, boundAt);
            EXPECT_NEAR(next.kappa, std::hypot(0.01, 0.0005), 1e-17);
            EXPECT_NEAR(next.phi, std::atan2(0.0005, 0.01), 1e-15);

            // Through the straight shape without a jump: the bend comes out on the other side.
            const Bend through =
                applyMode(TeleopMode::CoupledVelocity, {0.0003, 0.0}, {-1.0, 0.0}, thesisSteps, boundAt);
            EXPECT_NEAR(through.kappa, 0.0002, 1e-17);
            EXPECT_EQ(through.phi, -M_PI);

            const Bend scaled =
                applyMode(TeleopMode::CoupledVelocity, {0.02, M_PI / 2.0}, {0.4, -0.2}, thesisSteps, boundAt);
            EXPECT_NEAR(scaled.vector().x(), 0.4 * 0.0005, 1e-17);
            EXPECT_NEAR(scaled.vector().y(), 0.02 - 0.2 * 0.0005, 1e-17);
        }

        TEST(TeleopMode, NamesRoundTrip)
        {
            for (const TeleopMode mode :
                 {TeleopMode::Position, TeleopMode::IndependentVelocity, TeleopMode::CoupledVelocity})
                EXPECT_EQ(parseTeleopMode(toString(mode), "--mode"), mode);
            test::expectInputError([] { parseTeleopMode("fast", "--mode"); }, {"--mode", "fast"});
        }
    } // namespace
} // namespace crplan
