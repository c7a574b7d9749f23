// Eq. 1-4 of docs/teleoperation.md: axis normalisation with dead zones, the throttle, the mounting.
#include "InputErrors.hpp"

#include "crplan/teleop/ControlInput.hpp"
#include "crplan/teleop/StickNormalisation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace crplan
{
    namespace
    {
        TEST(StickNormalisationAxis, DeadZoneThenLinearToTheEnds)
        {
            const AxisCalibration unit{0.0, 2.0, 0.1};
            EXPECT_EQ(normaliseAxis(0.0, unit), 0.0);
            EXPECT_EQ(normaliseAxis(0.1, unit), 0.0);
            EXPECT_EQ(normaliseAxis(-0.05, unit), 0.0);
            EXPECT_NEAR(normaliseAxis(0.55, unit), 0.5, 1e-15);
            EXPECT_NEAR(normaliseAxis(-0.55, unit), -0.5, 1e-15);
            EXPECT_EQ(normaliseAxis(1.0, unit), 1.0);
            EXPECT_EQ(normaliseAxis(-1.0, unit), -1.0);
            // Continuous at the dead zone's edge.
            EXPECT_LT(normaliseAxis(0.1 + 1e-9, unit), 1e-8);
        }

        TEST(StickNormalisationAxis, OffCentreRawUnitsAndClamping)
        {
            const AxisCalibration raw{100.0, 200.0, 10.0};
            EXPECT_NEAR(normaliseAxis(150.0, raw), 40.0 / 90.0, 1e-15);
            EXPECT_NEAR(normaliseAxis(40.0, raw), -50.0 / 90.0, 1e-15);
            EXPECT_EQ(normaliseAxis(500.0, raw), 1.0);
            EXPECT_EQ(normaliseAxis(-500.0, raw), -1.0);
            EXPECT_EQ(normaliseAxis(std::nan(""), raw), 0.0);
        }

        TEST(StickNormalisationThrottle, MinimumIsOneMaximumIsZero)
        {
            const ThrottleCalibration throttle{-1.0, 1.0};
            EXPECT_EQ(normaliseThrottle(-1.0, throttle), 1.0);
            EXPECT_EQ(normaliseThrottle(1.0, throttle), 0.0);
            EXPECT_EQ(normaliseThrottle(0.0, throttle), 0.5);
            EXPECT_EQ(normaliseThrottle(0.5, throttle), 0.25);
            EXPECT_EQ(normaliseThrottle(3.0, throttle), 0.0);
            EXPECT_EQ(normaliseThrottle(-3.0, throttle), 1.0);
        }

        TEST(StickNormalisation, BadCalibrationsAreInputErrors)
        {
            test::expectInputError([] { normaliseAxis(0.0, {0.0, 2.0, 1.0}); }, {"dead zone"});
            test::expectInputError([] { normaliseAxis(0.0, {0.0, 2.0, -0.1}); }, {"dead zone"});
            test::expectInputError([] { normaliseThrottle(0.0, {1.0, 1.0}); }, {"throttle"});
        }

        TEST(StickNormalisationMounting, ThesisMatrixIsEq3And4)
        {
            const Mounting airOctor = Mounting::thesisAirOctor();
            const double r3 = std::sqrt(3.0) / 2.0;
            for (const Eigen::Vector2d stick : {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0),
                                                Eigen::Vector2d(0.3, -0.7), Eigen::Vector2d(-0.9, 0.2)})
            {
                const Eigen::Vector2d mapped = airOctor.apply(stick);
                EXPECT_NEAR(mapped.x(), -r3 * stick.x() + 0.5 * stick.y(), 1e-15);
                EXPECT_NEAR(mapped.y(), 0.5 * stick.x() + r3 * stick.y(), 1e-15);
                EXPECT_NEAR(mapped.norm(), stick.norm(), 1e-15);
            }
            // A reflection: the stick angle ψ goes to 5π/6 − ψ.
            const double psi = 0.4;
            const Eigen::Vector2d mapped = airOctor.apply({std::cos(psi), std::sin(psi)});
            EXPECT_NEAR(std::atan2(mapped.y(), mapped.x()), 5.0 * M_PI / 6.0 - psi, 1e-15);
        }

        TEST(StickNormalisationMounting, PlainRotationKeepsHandedness)
        {
            const Eigen::Vector2d mapped = Mounting{M_PI / 2.0, false}.apply({1.0, 0.0});
            EXPECT_NEAR(mapped.x(), 0.0, 1e-15);
            EXPECT_NEAR(mapped.y(), 1.0, 1e-15);
        }

        TEST(StickNormalisationHat, SdlBitsToDirections)
        {
            EXPECT_EQ(hatFromBits(0), HatDirection::Centred);
            EXPECT_EQ(hatFromBits(1), HatDirection::Up);
            EXPECT_EQ(hatFromBits(1 | 2), HatDirection::UpRight);
            EXPECT_EQ(hatFromBits(2), HatDirection::Right);
            EXPECT_EQ(hatFromBits(4 | 2), HatDirection::DownRight);
            EXPECT_EQ(hatFromBits(4), HatDirection::Down);
            EXPECT_EQ(hatFromBits(4 | 8), HatDirection::DownLeft);
            EXPECT_EQ(hatFromBits(8), HatDirection::Left);
            EXPECT_EQ(hatFromBits(1 | 8), HatDirection::UpLeft);
            EXPECT_EQ(hatFromBits(1 | 4), HatDirection::Centred);
        }

        TEST(StickNormalisationMapping, RawTickToControlInput)
        {
            InputMapping mapping;
            mapping.throttle = 2;
            const RawTick tick{{32767.5, -2000.0, -32768.0}, {false, true, false, false, true}, 1};
            const ControlInput input = mapping.map(tick);
            EXPECT_EQ(input.stick.x(), 1.0);
            EXPECT_EQ(input.stick.y(), 0.0);
            EXPECT_EQ(*input.throttle, 1.0);
            EXPECT_EQ(input.selection, (std::array<bool, 4>{false, true, false, false}));
            EXPECT_TRUE(input.modeHeld);
            EXPECT_EQ(input.hat, HatDirection::Up);
            test::expectInputError(
                [&] {
                    mapping.map({{0.0, 0.0}, {false, false, false, false, false}, 0});
                },
                {"axis 2"});
            test::expectInputError([&] { mapping.map({{0.0, 0.0, 0.0}, {false}, 0}); }, {"button"});
        }
    } // namespace
} // namespace crplan
