// The control step of docs/teleoperation.md: modes on the arm, the Jones limits under any input,
// several sections drawn together (§6), selection and mode buttons, the guard.
#include "InputErrors.hpp"
#include "Randomized.hpp"
#include "Robots.hpp"

#include "crplan/core/BendingVector.hpp"
#include "crplan/teleop/TeleopController.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace crplan
{
    namespace
    {
        using test::octArm;

        ControlInput stick(double x, double y)
        {
            ControlInput input;
            input.stick = {x, y};
            return input;
        }

        ControlInput pressed(SelectionButton button)
        {
            ControlInput input;
            input.selection[static_cast<std::size_t>(button)] = true;
            return input;
        }

        ControlInput modeChoice(HatDirection hat, bool held = true)
        {
            ControlInput input;
            input.modeHeld = held;
            input.hat = hat;
            return input;
        }

        Shape bentStart()
        {
            return {{35.0, 0.03, 0.5}, {33.0, 0.02, -2.0}, {40.0, 0.05, 2.5}};
        }

        TeleopSettings withMode(TeleopMode mode)
        {
            TeleopSettings settings;
            settings.mode = mode;
            return settings;
        }

        double spread(const Robot &robot, const Shape &shape)
        {
            double largest = 0.0;
            for (std::size_t i = 1; i < robot.size(); ++i)
                largest = std::max(largest, (bendingVector(shape[i], MotionMode::Spatial) -
                                             bendingVector(shape[0], MotionMode::Spatial))
                                                .norm());
            return largest;
        }

        TEST(TeleopController, CoupledStepOnTheBaseSection)
        {
            TeleopController controller(octArm(), MotionMode::Spatial, bentStart());
            const Shape before = controller.shape();
            const Shape &after = controller.step(stick(0.0, 1.0)).shape;
            const Eigen::Vector2d expected =
                bendingVector(before[0], MotionMode::Spatial) + Eigen::Vector2d(0.0, 0.0005);
            EXPECT_NEAR(bendingVector(after[0], MotionMode::Spatial).x(), expected.x(), 1e-16);
            EXPECT_NEAR(bendingVector(after[0], MotionMode::Spatial).y(), expected.y(), 1e-16);
            EXPECT_EQ(after[0].s, before[0].s);
            // The inactive sections are untouched.
            EXPECT_EQ(after[1].kappa, before[1].kappa);
            EXPECT_EQ(after[2].phi, before[2].phi);
        }

        TEST(TeleopController, IndependentAndPositionStepsOnTheBaseSection)
        {
            TeleopController independent(octArm(), MotionMode::Spatial, bentStart(),
                                         withMode(TeleopMode::IndependentVelocity));
            const Shape &next = independent.step(stick(1.0, -0.5)).shape;
            EXPECT_NEAR(next[0].kappa, 0.03 + 0.0001, 1e-15);
            EXPECT_NEAR(next[0].phi, 0.5 - 0.0005, 1e-13);

            TeleopController position(octArm(), MotionMode::Spatial, bentStart(), withMode(TeleopMode::Position));
            const Shape &bent = position.step(stick(0.0, 0.5)).shape;
            EXPECT_NEAR(bent[0].phi, M_PI / 2.0, 1e-15);
            EXPECT_NEAR(bent[0].kappa, 0.5 * JonesLimits(octArm().section(0)).kappaMax(35.0, M_PI / 2.0), 1e-15);
        }

        TEST(TeleopController, ThrottleSetsTheLengthAtTheLengthRate)
        {
            TeleopSettings settings;
            settings.lengthStep = 0.5;
            TeleopController controller(octArm(), MotionMode::Spatial, bentStart(), settings);
            ControlInput input;
            input.throttle = 1.0; // l_max = 42 on the base section
            EXPECT_EQ(controller.step(input).shape[0].s, 35.5);
            for (int n = 0; n < 20; ++n)
                controller.step(input);
            EXPECT_EQ(controller.shape()[0].s, 42.0);
            EXPECT_TRUE(withinLimits(controller.robot(), controller.shape().data()));
        }

        TEST(TeleopController, CentredStickMovesNothingInAnyModeOrRun)
        {
            for (const TeleopMode mode : {TeleopMode::IndependentVelocity, TeleopMode::CoupledVelocity})
            {
                TeleopController controller(octArm(), MotionMode::Spatial, bentStart(), withMode(mode));
                controller.step(pressed(SelectionButton::Grow));
                controller.step({});
                controller.step(pressed(SelectionButton::Grow));
                ASSERT_EQ(controller.active().count, 3u);
                for (int n = 0; n < 1000; ++n)
                    controller.step({});
                for (std::size_t i = 0; i < 3; ++i)
                {
                    EXPECT_EQ(controller.shape()[i].s, bentStart()[i].s);
                    EXPECT_EQ(controller.shape()[i].kappa, bentStart()[i].kappa);
                    EXPECT_EQ(controller.shape()[i].phi, bentStart()[i].phi);
                }
            }
        }

        TEST(TeleopController, ActiveSectionsConvergeToTheCommandedBend)
        {
            TeleopController controller(octArm(), MotionMode::Spatial, bentStart(), withMode(TeleopMode::Position));
            controller.step(pressed(SelectionButton::Grow));
            controller.step({});
            controller.step(pressed(SelectionButton::Grow));
            const Robot robot = octArm();
            const double initial = spread(robot, controller.shape());
            double previous = initial;
            for (int n = 0; n < 4000; ++n)
            {
                controller.step(stick(0.0, 0.3));
                const double now = spread(robot, controller.shape());
                ASSERT_LE(now, previous * (1.0 + 1e-12));
                previous = now;
            }
            EXPECT_LT(previous, 1e-6 * initial);
            // The shared bend is the stick's, at 0.3 of the sections' mean bound.
            double meanBound = 0.0;
            for (std::size_t i = 0; i < 3; ++i)
                meanBound += JonesLimits(robot.section(i)).kappaMax(controller.shape()[i].s, M_PI / 2.0) / 3.0;
            for (std::size_t i = 0; i < 3; ++i)
            {
                EXPECT_NEAR(controller.shape()[i].phi, M_PI / 2.0, 1e-5);
                EXPECT_NEAR(controller.shape()[i].kappa, 0.3 * meanBound, 1e-6);
            }
        }

        TEST(TeleopController, CoupledSectionsDrawTogetherWhileTheStickIsPushed)
        {
            TeleopSettings settings;
            settings.pullGain = 0.5;
            TeleopController controller(octArm(), MotionMode::Spatial, bentStart(), settings);
            controller.step(pressed(SelectionButton::Grow));
            controller.step({});
            controller.step(pressed(SelectionButton::Grow));
            const Robot robot = octArm();
            const double initial = spread(robot, controller.shape());
            for (int n = 0; n < 200; ++n)
                controller.step(stick(0.5, 0.0));
            EXPECT_LT(spread(robot, controller.shape()), 1e-9 * initial);
        }

        TEST(TeleopController, RandomTicksNeverLeaveTheLimits)
        {
            const Robot robot = octArm();
            ompl::RNG rng(15);
            for (const MotionMode motion : {MotionMode::Spatial, MotionMode::PlanarYZ})
            {
                TeleopSettings settings;
                settings.lengthStep = 0.5;
                TeleopController controller(robot, motion, bentStart(), settings);
                ControlInput input;
                for (std::size_t n = 0; n < test::trials(500000); ++n)
                {
                    // Hold each input for a while, so that the velocity modes reach the limits.
                    if (rng.uniform01() < 0.01)
                    {
                        input.stick = {rng.uniformReal(-1.0, 1.0), rng.uniformReal(-1.0, 1.0)};
                        input.throttle = rng.uniform01() < 0.2 ? std::nullopt : std::optional(rng.uniform01());
                        for (bool &held : input.selection)
                            held = rng.uniform01() < 0.3;
                        input.modeHeld = rng.uniform01() < 0.5;
                        input.hat = static_cast<HatDirection>(rng.uniformInt(0, 8));
                    }
                    const Shape &shape = controller.step(input).shape;
                    ASSERT_TRUE(withinLimits(robot, shape.data())) << "tick " << n;
                }
            }
        }

        TEST(TeleopController, HeldStickAtTheLimitStaysOnTheLimitSurface)
        {
            const Robot robot = octArm();
            TeleopController controller(robot, MotionMode::Spatial, bentStart());
            bool clamped = false;
            for (int n = 0; n < 1000; ++n)
                clamped = controller.step(stick(1.0, 0.0)).clamped;
            EXPECT_TRUE(clamped);
            const SectionShape &base = controller.shape()[0];
            EXPECT_EQ(base.kappa, JonesLimits(robot.section(0)).kappaMax(base.s, base.phi));
            EXPECT_NEAR(base.phi, 0.0, 1e-3);
        }

        TEST(TeleopController, SelectionActsOncePerPress)
        {
            TeleopController controller(octArm(), MotionMode::Spatial, bentStart());
            for (int n = 0; n < 5; ++n)
                controller.step(pressed(SelectionButton::BaseUp));
            EXPECT_EQ(controller.active().first, 1u);
            controller.step({});
            controller.step(pressed(SelectionButton::BaseUp));
            EXPECT_EQ(controller.active().first, 2u);
            controller.step(pressed(SelectionButton::BaseDown));
            controller.step(pressed(SelectionButton::Grow));
            EXPECT_EQ(controller.active().first, 1u);
            EXPECT_EQ(controller.active().count, 2u);
        }

        TEST(TeleopController, ModeButtonAndHatChooseTheMode)
        {
            TeleopController controller(octArm(), MotionMode::Spatial, bentStart());
            EXPECT_EQ(controller.mode(), TeleopMode::CoupledVelocity);
            controller.step(modeChoice(HatDirection::Right, false));
            EXPECT_EQ(controller.mode(), TeleopMode::CoupledVelocity);
            controller.step(modeChoice(HatDirection::Centred));
            controller.step(modeChoice(HatDirection::Right));
            EXPECT_EQ(controller.mode(), TeleopMode::IndependentVelocity);
            controller.step(modeChoice(HatDirection::Down));
            EXPECT_EQ(controller.mode(), TeleopMode::Position);
            // A direction without a mode changes nothing.
            controller.step(modeChoice(HatDirection::Left));
            EXPECT_EQ(controller.mode(), TeleopMode::Position);
            controller.step(modeChoice(HatDirection::Up));
            EXPECT_EQ(controller.mode(), TeleopMode::CoupledVelocity);
        }

        /// Refuses every shape whose base section bends more than a given curvature.
        class CurvatureFence : public StepGuard
        {
        public:
            explicit CurvatureFence(double kappa)
                : kappa_(kappa)
            {
            }
            bool accepts(const Shape &, const Shape &to) const override { return to[0].kappa <= kappa_; }

        private:
            double kappa_;
        };

        TEST(TeleopController, RefusedStepsLeaveTheArmWhereItWas)
        {
            const CurvatureFence fence(0.031);
            TeleopController controller(octArm(), MotionMode::Spatial, bentStart(), {}, &fence);
            int refused = 0;
            for (int n = 0; n < 100; ++n)
                refused += controller.step(stick(std::cos(0.5), std::sin(0.5))).refused;
            EXPECT_GT(refused, 90);
            EXPECT_LE(controller.shape()[0].kappa, 0.031);
            EXPECT_GT(controller.shape()[0].kappa, 0.0305 - 1e-12); // one step (δ = 0.0005) short of the fence
            // Backing off is accepted.
            EXPECT_FALSE(controller.step(stick(-std::cos(0.5), -std::sin(0.5))).refused);
        }

        TEST(TeleopController, BadStartsAreInputErrors)
        {
            test::expectInputError(
                [] {
                    TeleopController(octArm(), MotionMode::Spatial, {{35.0, 0.0, 0.0}});
                },
                {"start shape"});
            test::expectInputError(
                [] {
                    TeleopController(octArm(), MotionMode::Spatial,
                                     {{35.0, 0.5, 0.0}, {33.0, 0.0, 0.0}, {40.0, 0.0, 0.0}});
                },
                {"section 1", "kappa_max"});
            TeleopSettings settings;
            settings.pullGain = 0.9;
            test::expectInputError([&] { TeleopController(octArm(), MotionMode::Spatial, bentStart(), settings); },
                                   {"pull gain"});
        }
    } // namespace
} // namespace crplan
