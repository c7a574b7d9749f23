// ArmValidityChecker and ArmMotionValidator on the real ShapeStateSpace: Jones limits and
// collisions in the thesis pipe scene (docs/experiment.md), clearance, certified motions, threads.
#include "crplan/base/ArmMotionValidator.hpp"
#include "crplan/base/ArmValidityChecker.hpp"

#include "crplan/core/Error.hpp"

#include "Obstacles.hpp"
#include "Randomized.hpp"
#include "Robots.hpp"
#include "Scenes.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <gtest/gtest.h>

#include <atomic>
#include <optional>
#include <cmath>
#include <thread>

namespace crplan
{
    namespace
    {
        using ompl::base::ScopedState;
        using ompl::base::SpaceInformation;
        using ompl::base::SpaceInformationPtr;
        using ompl::base::State;

        const double pi = std::acos(-1.0);

        using test::octArm;

        /// The thesis pipe (docs/experiment.md) plus a small ball just above the straight arm's tip (z = 111).
        Scene pipeScene(bool withBall = false)
        {
            std::vector<Obstacle> obstacles{test::pipe()};
            if (withBall)
                obstacles.push_back(test::sphere({0, 0, 118}, 4));
            return test::sceneWith(obstacles);
        }

        struct PipeProblem
        {
            explicit PipeProblem(const Scene &scene)
                : space(std::make_shared<ShapeStateSpace>(scene.robot))
                , si(std::make_shared<SpaceInformation>(space))
                , world(std::make_shared<CollisionWorld>(scene))
            {
                si->setStateValidityChecker(std::make_shared<ArmValidityChecker>(si, world));
                si->setMotionValidator(std::make_shared<ArmMotionValidator>(si));
                si->setup();
            }

            ScopedState<> state(const Shape &shape) const
            {
                ScopedState<> s(space);
                space->fromShape(shape, s.get());
                return s;
            }

            std::shared_ptr<ShapeStateSpace> space;
            SpaceInformationPtr si;
            std::shared_ptr<CollisionWorld> world;
        };

        Shape fromEndpoints(const Points &endpoints)
        {
            return inverseKinematics(octArm(), endpoints);
        }

        const Shape start{{30, 0, 0}, {30, 0, 0}, {35, 0, 0}}; // docs/experiment.md, straight
        const Points goal{{0, -3, 35}, {0, -29, 58}, {0, -65, 81}};
        /// The tip's end-point 6.3 from the pipe's axis: inside the pipe itself.
        const Points intoThePipe{{0, -3, 35}, {0, -30, 60}, {0, -36, 82}};

        /// Both sections bent by κ in the plane φ: from φ = 0 to φ = π the docs/path-measures.md interpolation
        /// passes through the straight arm half-way.
        Shape bentAll(double phi)
        {
            return {{35, 0.03, phi}, {35, 0.03, phi}, {43, 0.03, phi}};
        }
    } // namespace

    TEST(ValidityChecker, ThesisConfigurations)
    {
        const PipeProblem problem(pipeScene());
        const auto &checker = *problem.si->getStateValidityChecker();
        EXPECT_EQ(checker.getSpecs().clearanceComputationType, ompl::base::StateValidityCheckerSpecs::EXACT);

        double dist = -1.0;
        EXPECT_TRUE(checker.isValid(problem.state(start).get(), dist));
        EXPECT_NEAR(dist, 17.0, 1e-12); // 30 − 8.5 − 4.5 (docs/experiment.md)
        EXPECT_NEAR(checker.clearance(problem.state(start).get()), 17.0, 1e-12);

        const Shape goalShape = fromEndpoints(goal);
        ASSERT_TRUE(withinLimits(octArm(), goalShape.data()));
        EXPECT_TRUE(checker.isValid(problem.state(goalShape).get()));
        EXPECT_GT(checker.clearance(problem.state(goalShape).get()), 0.0);

        const Shape collides = fromEndpoints(intoThePipe);
        ASSERT_TRUE(withinLimits(octArm(), collides.data())); // invalid by collision alone
        EXPECT_FALSE(checker.isValid(problem.state(collides).get()));
        EXPECT_FALSE(checker.isValid(problem.state(collides).get(), dist));
        EXPECT_EQ(dist, 0.0);

        // Free of the pipe but outside the limits: too short a base, then too much curvature.
        Shape shortBase = start;
        shortBase[0].s = 25;
        EXPECT_FALSE(problem.world->inCollision(shortBase.data()));
        EXPECT_FALSE(checker.isValid(problem.state(shortBase).get()));
        EXPECT_EQ(checker.clearance(problem.state(shortBase).get()), 0.0);
        Shape overBent = start;
        overBent[2].kappa = 1.01 * JonesLimits(octArm().section(2)).kappaMax(35, 0.3);
        overBent[2].phi = 0.3;
        EXPECT_FALSE(problem.world->inCollision(overBent.data()));
        EXPECT_FALSE(checker.isValid(problem.state(overBent).get()));
        overBent[2].kappa /= 1.02;
        EXPECT_TRUE(checker.isValid(problem.state(overBent).get()));
    }

    TEST(ValidityChecker, SafetyMarginRejectsStatesCloserThanIt)
    {
        // The straight start clears the pipe by 17 (docs/experiment.md): valid under a margin of
        // 16.9, invalid under one of 17.1, with the same clearance reported.
        for (const double margin : {16.9, 17.1})
        {
            Scene scene = pipeScene();
            scene.safetyMargin = margin;
            const PipeProblem problem(scene);
            const auto &checker = *problem.si->getStateValidityChecker();
            const bool expected = margin < 17.0;
            double dist = -1.0;
            EXPECT_EQ(checker.isValid(problem.state(start).get()), expected) << margin;
            EXPECT_EQ(checker.isValid(problem.state(start).get(), dist), expected) << margin;
            EXPECT_NEAR(dist, 17.0, 1e-12);
            EXPECT_NEAR(checker.clearance(problem.state(start).get()), 17.0, 1e-12);
        }
    }

    TEST(ValidityChecker, AgreesWithLimitsAndWorldOnSampledStates)
    {
        // Limit-valid shapes, every other one with its curvatures redrawn over the whole bounds
        // (often beyond the limits): violations, collisions and free states all occur.
        const PipeProblem problem(pipeScene());
        const auto &checker = *problem.si->getStateValidityChecker();
        const Robot robot = octArm();
        ScopedState<> state(problem.space);
        ompl::RNG rng(21);
        unsigned outside = 0, colliding = 0, valid = 0;
        const std::size_t count = test::trials(5000);
        for (std::size_t i = 0; i < count; ++i)
        {
            Shape shape = sampleShape(robot, rng);
            if (i % 2)
                for (std::size_t k = 0; k < shape.size(); ++k)
                    shape[k].kappa = rng.uniformReal(0.0, JonesLimits(robot.section(k)).kappaBound());
            problem.space->fromShape(shape, state.get());
            const bool limits = withinLimits(robot, shape.data());
            const bool hit = problem.world->inCollision(shape.data());
            ASSERT_EQ(checker.isValid(state.get()), limits && !hit) << "state " << i;
            double dist = -1.0;
            ASSERT_EQ(checker.isValid(state.get(), dist), limits && !hit);
            ASSERT_EQ(dist, limits ? problem.world->clearance(shape.data()) : 0.0);
            outside += !limits;
            colliding += limits && hit;
            valid += limits && !hit;
        }
        EXPECT_GT(outside, count / 50);
        EXPECT_GT(colliding, count / 50);
        EXPECT_GT(valid, count / 50);
    }

    TEST(ValidityChecker, RejectsForeignSpacesAndRobots)
    {
        const auto vectors = std::make_shared<ompl::base::RealVectorStateSpace>(9);
        vectors->setBounds(0, 1);
        const auto world = std::make_shared<CollisionWorld>(pipeScene());
        EXPECT_THROW(ArmValidityChecker(std::make_shared<SpaceInformation>(vectors), world), InputError);
        std::vector<SectionParams> sections = octArm().sections();
        sections[1].radius = 3.0;
        const auto other = std::make_shared<SpaceInformation>(std::make_shared<ShapeStateSpace>(Robot("x", sections)));
        EXPECT_THROW(ArmValidityChecker(other, world), InputError);
        EXPECT_THROW(ArmValidityChecker(other, nullptr), InputError);
        Robot moved = octArm();
        moved.setBasePose({Eigen::Vector3d(0.0, 0.0, 10.0), Eigen::Vector3d::Zero()});
        const auto elsewhere = std::make_shared<SpaceInformation>(std::make_shared<ShapeStateSpace>(moved));
        EXPECT_THROW(ArmValidityChecker(elsewhere, world), InputError);
    }

    /// The first t of `samples` + 1 evenly spaced along the motion whose state is invalid, or none.
    std::optional<double> firstInvalid(const PipeProblem &problem, const State *a, const State *b, double from,
                                       double to, unsigned samples)
    {
        ScopedState<> s(problem.space);
        for (unsigned k = 0; k <= samples; ++k)
        {
            const double t = from + (to - from) * k / samples;
            problem.space->interpolate(a, b, t, s.get());
            if (!problem.si->isValid(s.get()))
                return t;
        }
        return std::nullopt;
    }

    TEST(ValidityCheckerMotion, CertifiedMotionsAreValidAtEveryDenseSample)
    {
        // Random pairs of valid states in the pipe-and-ball scene, in both motion models: every
        // motion the validator accepts is valid at 1,000 states along it (an independent, dense
        // check), and most motions that are densely valid are accepted (the bound is not vacuous).
        for (const ShapeInterpolation model : {ShapeInterpolation::ActuatorLengths, ShapeInterpolation::BendingVector})
        {
            const PipeProblem problem(pipeScene(true));
            problem.space->setInterpolation(model);
            auto sampler = problem.space->allocStateSampler();
            ScopedState<> a(problem.space), b(problem.space);
            unsigned accepted = 0, denselyValid = 0;
            for (unsigned trial = 0; trial < test::trials(200);)
            {
                sampler->sampleUniform(a.get());
                sampler->sampleUniformNear(b.get(), a.get(), 0.1 * problem.space->getMaximumExtent());
                if (!problem.si->isValid(a.get()) || !problem.si->isValid(b.get()))
                    continue;
                ++trial;
                const bool certified = problem.si->checkMotion(a.get(), b.get());
                const bool dense = !firstInvalid(problem, a.get(), b.get(), 0.0, 1.0, 1000);
                if (certified)
                    EXPECT_TRUE(dense) << toString(model) << " trial " << trial;
                accepted += certified;
                denselyValid += dense;
            }
            EXPECT_GT(denselyValid, 0u);
            EXPECT_GE(accepted, 0.9 * denselyValid) << toString(model);
        }
    }

    TEST(ValidityCheckerMotion, FindsAnObstacleBetweenValidEnds)
    {
        // Bent one way, then the other: both ends clear the ball above the straight tip, the
        // straight arm half-way does not.
        const PipeProblem problem(pipeScene(true));
        const auto a = problem.state(bentAll(0.0)), b = problem.state(bentAll(pi));
        ASSERT_TRUE(problem.si->isValid(a.get()));
        ASSERT_TRUE(problem.si->isValid(b.get()));
        ScopedState<> middle(problem.space);
        problem.space->interpolate(a.get(), b.get(), 0.5, middle.get());
        ASSERT_FALSE(problem.si->isValid(middle.get()));
        EXPECT_FALSE(problem.si->checkMotion(a.get(), b.get()));

        // The certified prefix ends at a valid state just before the first contact.
        const auto &validator = *problem.si->getMotionValidator();
        ScopedState<> last(problem.space);
        std::pair<State *, double> lastValid{last.get(), -1.0};
        EXPECT_FALSE(validator.checkMotion(a.get(), b.get(), lastValid));
        EXPECT_GT(lastValid.second, 0.0);
        EXPECT_LT(lastValid.second, 0.5);
        EXPECT_TRUE(problem.si->isValid(last.get()));
        ScopedState<> expected(problem.space);
        problem.space->interpolate(a.get(), b.get(), lastValid.second, expected.get());
        EXPECT_EQ(problem.space->distance(last.get(), expected.get()), 0.0);
        EXPECT_FALSE(firstInvalid(problem, a.get(), b.get(), 0.0, lastValid.second, 2000));
        const std::optional<double> contact = firstInvalid(problem, a.get(), b.get(), 0.0, 1.0, 20000);
        ASSERT_TRUE(contact);
        EXPECT_LT(*contact - lastValid.second, 0.05);
        // The reverse motion meets the ball as far from b as the forward one from a (symmetry).
        std::pair<State *, double> back{nullptr, -1.0};
        EXPECT_FALSE(validator.checkMotion(b.get(), a.get(), back));
        EXPECT_NEAR(back.second, lastValid.second, 0.05);
    }

    TEST(ValidityCheckerMotion, RefusesMotionsThatLeaveTheLimitsBetweenValidEnds)
    {
        // With nothing to meet, only the limits decide. Bending-vector motions can leave them between
        // two valid shapes where s changes (docs/motion-model.md §2): each one that does (found by
        // dense sampling) is refused; actuator-length motions never leave them and are all accepted.
        const PipeProblem problem(test::sceneWith({}));
        auto sampler = problem.space->allocStateSampler();
        ScopedState<> a(problem.space), b(problem.space);
        unsigned leaving = 0;
        // Not fewer under the sanitizers: leaving motions are rare among uniform pairs (a few in 400).
        for (unsigned trial = 0; trial < 400; ++trial)
        {
            sampler->sampleUniform(a.get());
            sampler->sampleUniform(b.get());
            problem.space->setInterpolation(ShapeInterpolation::BendingVector);
            if (firstInvalid(problem, a.get(), b.get(), 0.0, 1.0, 500))
            {
                ++leaving;
                EXPECT_FALSE(problem.si->checkMotion(a.get(), b.get())) << "trial " << trial;
            }
            problem.space->setInterpolation(ShapeInterpolation::ActuatorLengths);
            EXPECT_TRUE(problem.si->checkMotion(a.get(), b.get())) << "trial " << trial;
        }
        EXPECT_GT(leaving, 0u);
    }

    TEST(ValidityCheckerMotion, SafetyMarginRejectsAMotionThatComesWithinIt)
    {
        // A ball above the tip of the straight arm half-way (s = 35, 35, 43: the tip's end at z = 129):
        // the bent ends keep farther from it than that straight arm, which touches nothing but comes
        // within a margin between the two.
        std::vector<Obstacle> obstacles{test::pipe(), test::sphere({0, 0, 140}, 4)};
        const PipeProblem free(test::sceneWith(obstacles));
        const auto a = free.state(bentAll(0.0)), b = free.state(bentAll(pi));
        ScopedState<> middle(free.space);
        free.space->interpolate(a.get(), b.get(), 0.5, middle.get());
        const auto &checker = *free.si->getStateValidityChecker();
        const double ends = std::min(checker.clearance(a.get()), checker.clearance(b.get()));
        const double closest = checker.clearance(middle.get());
        ASSERT_GT(closest, 0.0);
        ASSERT_GT(ends, closest + 0.5);
        EXPECT_TRUE(free.si->checkMotion(a.get(), b.get()));

        Scene scene = test::sceneWith(obstacles);
        scene.safetyMargin = (closest + ends) / 2;
        const PipeProblem careful(scene);
        EXPECT_TRUE(careful.si->isValid(a.get()));
        EXPECT_TRUE(careful.si->isValid(b.get()));
        EXPECT_FALSE(careful.si->isValid(middle.get()));
        EXPECT_FALSE(careful.si->checkMotion(a.get(), b.get()));
        std::pair<State *, double> lastValid{nullptr, -1.0};
        EXPECT_FALSE(careful.si->getMotionValidator()->checkMotion(a.get(), b.get(), lastValid));
        EXPECT_GT(lastValid.second, 0.0);
        EXPECT_LT(lastValid.second, 0.5);
    }

    TEST(ValidityCheckerMotion, ConcurrentChecksMatchSerialResults)
    {
        const PipeProblem problem(pipeScene(true));
        auto sampler = problem.space->allocStateSampler();
        std::vector<ScopedState<>> states;
        for (std::size_t i = 0; i < 2 * test::trials(200); ++i)
        {
            states.emplace_back(problem.space);
            sampler->sampleUniform(states.back().get());
        }
        const auto &checker = *problem.si->getStateValidityChecker();
        const auto &validator = *problem.si->getMotionValidator();
        const std::size_t pairs = states.size() / 2;
        std::vector<int> serialMotion(pairs), serialValid(pairs);
        std::vector<double> serialClearance(pairs);
        for (std::size_t i = 0; i < pairs; ++i)
        {
            serialMotion[i] = validator.checkMotion(states[2 * i].get(), states[2 * i + 1].get());
            serialValid[i] = checker.isValid(states[2 * i].get());
            serialClearance[i] = checker.clearance(states[2 * i].get());
        }
        const unsigned threads = 3;
        std::vector<std::vector<int>> motion(threads, std::vector<int>(pairs)), valid = motion;
        std::vector<std::vector<double>> clearance(threads, std::vector<double>(pairs));
        std::vector<std::thread> pool;
        for (unsigned t = 0; t < threads; ++t)
            pool.emplace_back(
                [&, t]
                {
                    for (std::size_t j = 0; j < pairs; ++j)
                    {
                        const std::size_t i = (j + t * pairs / threads) % pairs;
                        motion[t][i] = validator.checkMotion(states[2 * i].get(), states[2 * i + 1].get());
                        valid[t][i] = checker.isValid(states[2 * i].get());
                        clearance[t][i] = checker.clearance(states[2 * i].get());
                    }
                });
        for (auto &thread : pool)
            thread.join();
        for (unsigned t = 0; t < threads; ++t)
        {
            EXPECT_EQ(motion[t], serialMotion);
            EXPECT_EQ(valid[t], serialValid);
            EXPECT_EQ(clearance[t], serialClearance);
        }
        // Both outcomes occur, or the comparison says little.
        EXPECT_GT(std::count(serialMotion.begin(), serialMotion.end(), 1), 0);
        EXPECT_GT(std::count(serialMotion.begin(), serialMotion.end(), 0), 0);
    }
} // namespace crplan
