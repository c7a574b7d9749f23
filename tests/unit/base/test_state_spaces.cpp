// The two OMPL state spaces (docs/kinematics.md, docs/jones-limits.md and docs/path-measures.md): OMPL's own sanity checks, the interpolation of docs/path-measures.md,
// the metric, serialization, the conversions between shapes, end-points and the two spaces' states,
// and the samplers' Jones-limit validity.
#include "crplan/core/BendingVector.hpp"
#include "crplan/base/EndpointStateSpace.hpp"
#include "crplan/base/ShapeStateSpace.hpp"

#include "Randomized.hpp"
#include "Robots.hpp"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Exception.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <tuple>
#include <vector>

namespace crplan
{
    namespace
    {
        using ompl::base::ScopedState;
        using ompl::base::State;

        using test::octArm;

        /// Loop counts: test::trials(), at least one.
        int scaled(int releaseCount)
        {
            return std::max(1, int(test::trials(std::size_t(releaseCount))));
        }

        /// Sections of any proportions: unlike test::randomSectionParams(), their limit-valid shapes
        /// may curl past a whole turn (see recoverableShape()).
        SectionParams randomSection(ompl::RNG &rng)
        {
            SectionParams p;
            p.lMin = rng.uniformReal(10.0, 40.0);
            p.lMax = p.lMin + rng.uniformReal(2.0, 25.0);
            p.d = rng.uniformReal(1.0, 5.0);
            p.deadLength = rng.uniformReal(0.0, 8.0);
            p.radius = rng.uniformReal(1.0, 5.0);
            return p;
        }

        Robot randomRobot(ompl::RNG &rng, std::size_t sections)
        {
            std::vector<SectionParams> params;
            for (std::size_t i = 0; i < sections; ++i)
                params.push_back(randomSection(rng));
            return Robot("random", params, test::randomBasePose(rng));
        }

        /// Actuator lengths within [l_min, l_max] up to `slack` (cm): the Jones limits (docs/jones-limits.md) as
        /// the actuators see them, independent of JonesLimits::contains.
        bool actuatorsWithin(const Robot &robot, const Shape &shape, double slack)
        {
            for (std::size_t i = 0; i < robot.size(); ++i)
                for (const double l : JonesLimits(robot.section(i)).actuatorLengths(shape[i]))
                    if (!(l >= robot.section(i).lMin - slack && l <= robot.section(i).lMax + slack))
                        return false;
            return true;
        }

        bool isPlanar(const Shape &shape)
        {
            for (const SectionShape &section : shape)
                if (std::abs(section.phi) != M_PI / 2.0)
                    return false;
            return true;
        }

        /// Within the bounds but not necessarily within the Jones limits.
        Shape randomInBounds(const ShapeStateSpace &space, ompl::RNG &rng)
        {
            Shape shape(space.robot().size());
            for (std::size_t i = 0; i < shape.size(); ++i)
            {
                const SectionParams &p = space.robot().section(i);
                shape[i].s = rng.uniformReal(p.lMin, p.lMax);
                shape[i].kappa = rng.uniformReal(0.0, space.limits(i).kappaBound());
                shape[i].phi = space.motionMode() == MotionMode::PlanarYZ ? (rng.uniformBool() ? M_PI / 2.0 : -M_PI / 2.0)
                                                                  : rng.uniformReal(-M_PI, M_PI);
            }
            return shape;
        }

        void expectSane(const ompl::base::StateSpace &space)
        {
            try
            {
                // Every check (~0), distances of different states above 1e-12, rounding slack 1e-9.
                space.sanityChecks(1e-12, 1e-9, ~0u);
            }
            catch (const ompl::Exception &e)
            {
                ADD_FAILURE() << space.getName() << ": " << e.what();
            }
        }

        /// Random robots with 1-6 sections, spatial and planar, each with its two spaces.
        class StateSpaces : public ::testing::TestWithParam<std::tuple<int, MotionMode>>
        {
        protected:
            std::size_t sections() const { return static_cast<std::size_t>(std::get<0>(GetParam())); }
            MotionMode motionMode() const { return std::get<1>(GetParam()); }
            bool planar() const { return motionMode() == MotionMode::PlanarYZ; }

            void SetUp() override
            {
                shapes_->setup();
                endpoints_->setup();
            }

            Shape validShape() { return sampleShape(robot_, rng_, motionMode()); }

            /// Within the limits and given back by IK, with a margin from the θ = 2π singularity.
            Shape recoverableShape()
            {
                Shape shape = validShape();
                while (std::any_of(shape.begin(), shape.end(),
                                   [](const SectionShape &section) { return section.theta() > 2.0 * M_PI - 0.1; }))
                    shape = validShape();
                return shape;
            }

            ompl::RNG rng_{static_cast<std::uint_fast32_t>(100 * std::get<0>(GetParam()) +
                                                           static_cast<int>(std::get<1>(GetParam())))};
            Robot robot_{randomRobot(rng_, sections())};
            std::shared_ptr<ShapeStateSpace> shapes_{std::make_shared<ShapeStateSpace>(robot_, motionMode())};
            std::shared_ptr<EndpointStateSpace> endpoints_{std::make_shared<EndpointStateSpace>(robot_, motionMode())};
        };

        TEST_P(StateSpaces, PassOmplSanityChecks)
        {
            expectSane(*shapes_);
            expectSane(*endpoints_);
        }

        TEST_P(StateSpaces, DimensionsAndValueLocations)
        {
            const unsigned int perSection = planar() ? 2 : 3;
            EXPECT_EQ(shapes_->getDimension(), perSection * sections());
            EXPECT_EQ(endpoints_->getDimension(), perSection * sections());
            EXPECT_EQ(shapes_->getName().rfind("Shape", 0), 0u);
            EXPECT_EQ(endpoints_->getName().rfind("Endpoint", 0), 0u);

            // OMPL's generic code reaches every stored (s, κ, φ) through the value locations.
            ASSERT_EQ(shapes_->getValueLocations().size(), 3 * sections());
            ScopedState<ShapeStateSpace> state(shapes_), copy(shapes_);
            shapes_->fromShape(validShape(), state.get());
            std::vector<double> reals;
            shapes_->copyToReals(reals, state.get());
            for (std::size_t i = 0; i < sections(); ++i)
                EXPECT_EQ(reals[3 * i + 1], state->section(i).kappa);
            shapes_->copyFromReals(copy.get(), reals);
            EXPECT_EQ(shapes_->toShape(copy.get())[0].phi, shapes_->toShape(state.get())[0].phi);
            EXPECT_TRUE(shapes_->equalStates(state.get(), copy.get()));
            EXPECT_EQ(shapes_->getValueAddressAtIndex(state.get(), 3 * sections()), nullptr);
        }

        TEST_P(StateSpaces, InterpolationIsLinearInLengthAndBendingVector)
        {
            shapes_->setInterpolation(ShapeInterpolation::BendingVector); // the default is actuator lengths
            ScopedState<ShapeStateSpace> from(shapes_), to(shapes_), between(shapes_);
            for (int k = 0; k < scaled(200); ++k)
            {
                shapes_->fromShape(validShape(), from.get());
                shapes_->fromShape(validShape(), to.get());
                const double total = shapes_->distance(from.get(), to.get());
                for (const double t : {0.0, 0.2, 0.5, 0.9, 1.0})
                {
                    shapes_->interpolate(from.get(), to.get(), t, between.get());
                    for (std::size_t i = 0; i < sections(); ++i)
                    {
                        const SectionShape a = from->section(i), b = to->section(i), m = between->section(i);
                        EXPECT_NEAR(m.s, (1.0 - t) * a.s + t * b.s, 1e-12);
                        const Eigen::Vector2d expected =
                            (1.0 - t) * bendingVector(a, motionMode()) + t * bendingVector(b, motionMode());
                        EXPECT_LT((bendingVector(m, motionMode()) - expected).norm(), 1e-14);
                    }
                    // The interpolant is the metric's geodesic.
                    EXPECT_NEAR(shapes_->distance(from.get(), between.get()), t * total, 1e-9);
                    EXPECT_NEAR(shapes_->distance(between.get(), to.get()), (1.0 - t) * total, 1e-9);
                }
            }
        }

        TEST_P(StateSpaces, InterpolatedActuatorLengthsFollowTheProductRule)
        {
            shapes_->setInterpolation(ShapeInterpolation::BendingVector); // the product rule is the bending motion's
            // l_j = s·g_j with g_j = 1 + d·κ·f_j(φ) linear in the bending vector (eq. 51-53), so along
            // docs/path-measures.md's interpolation l_j(t) = lerp(l_j) − t(1−t)·Δs·Δg_j: within the limits whenever
            // Δs = 0, off by at most |Δs·Δg_j|/4 otherwise.
            ScopedState<ShapeStateSpace> from(shapes_), to(shapes_), between(shapes_);
            for (int k = 0; k < scaled(200); ++k)
            {
                Shape a = validShape(), b = validShape();
                if (k % 2 == 0)
                    for (std::size_t i = 0; i < sections(); ++i)
                    {
                        // Same length: redraw b's curvature within the limits at a's s.
                        b[i].s = a[i].s;
                        b[i].kappa = shapes_->limits(i).kappaMax(b[i].s, b[i].phi) * rng_.uniform01();
                    }
                shapes_->fromShape(a, from.get());
                shapes_->fromShape(b, to.get());
                for (const double t : {0.25, 0.5, 0.7})
                {
                    shapes_->interpolate(from.get(), to.get(), t, between.get());
                    const Shape m = shapes_->toShape(between.get());
                    for (std::size_t i = 0; i < sections(); ++i)
                    {
                        const JonesLimits &limits = shapes_->limits(i);
                        const auto la = limits.actuatorLengths(a[i]), lb = limits.actuatorLengths(b[i]);
                        const auto lm = limits.actuatorLengths(m[i]);
                        for (int j = 0; j < 3; ++j)
                        {
                            const double dg = lb[j] / b[i].s - la[j] / a[i].s;
                            const double lerp = (1.0 - t) * la[j] + t * lb[j];
                            EXPECT_NEAR(lm[j], lerp - t * (1.0 - t) * (b[i].s - a[i].s) * dg, 1e-9);
                        }
                    }
                    if (k % 2 == 0)
                        EXPECT_TRUE(actuatorsWithin(robot_, m, 1e-9));
                }
            }
        }

        TEST_P(StateSpaces, ActuatorInterpolationKeepsEveryEdgeWithinTheLimits)
        {
            // docs/trajectories.md §2: the actuator lengths move linearly, so every interpolated
            // state between limit-valid ends (here on the limit surface, where bending-vector edges
            // leave it most) is within the limits; the ends are returned exactly.
            shapes_->setInterpolation(ShapeInterpolation::ActuatorLengths);
            ScopedState<ShapeStateSpace> from(shapes_), to(shapes_), between(shapes_);
            for (int k = 0; k < scaled(200); ++k)
            {
                Shape a = validShape(), b = validShape();
                for (std::size_t i = 0; i < sections(); ++i)
                {
                    a[i].kappa = shapes_->limits(i).kappaMax(a[i].s, a[i].phi);
                    b[i].kappa = shapes_->limits(i).kappaMax(b[i].s, b[i].phi);
                }
                shapes_->fromShape(a, from.get());
                shapes_->fromShape(b, to.get());
                for (const double t : {0.0, 0.1, 0.25, 0.5, 0.7, 0.95, 1.0})
                {
                    shapes_->interpolate(from.get(), to.get(), t, between.get());
                    const Shape m = shapes_->toShape(between.get());
                    ASSERT_TRUE(withinLimits(robot_, m.data())) << "t = " << t;
                    for (std::size_t i = 0; i < sections(); ++i)
                    {
                        const auto la = shapes_->limits(i).actuatorLengths(a[i]);
                        const auto lb = shapes_->limits(i).actuatorLengths(b[i]);
                        const auto lm = shapes_->limits(i).actuatorLengths(m[i]);
                        if (!planar())
                            for (int j = 0; j < 3; ++j)
                                EXPECT_NEAR(lm[j], (1.0 - t) * la[j] + t * lb[j], 1e-9);
                    }
                }
                shapes_->interpolate(from.get(), to.get(), 1.0, between.get());
                EXPECT_TRUE(shapes_->equalStates(between.get(), to.get()));
            }
        }

        TEST_P(StateSpaces, DistanceIsAMetric)
        {
            ScopedState<ShapeStateSpace> a(shapes_), b(shapes_), c(shapes_);
            for (int k = 0; k < scaled(1000); ++k)
            {
                shapes_->fromShape(randomInBounds(*shapes_, rng_), a.get());
                shapes_->fromShape(randomInBounds(*shapes_, rng_), b.get());
                shapes_->fromShape(k % 3 == 0 ? shapes_->toShape(a.get()) : randomInBounds(*shapes_, rng_), c.get());
                if (k % 5 == 0)
                    for (std::size_t i = 0; i < sections(); ++i)
                        b->values[3 * i + 1] = 0.0; // straight sections: φ must not matter
                const double ab = shapes_->distance(a.get(), b.get()), bc = shapes_->distance(b.get(), c.get());
                const double ac = shapes_->distance(a.get(), c.get());
                EXPECT_EQ(shapes_->distance(a.get(), a.get()), 0.0);
                EXPECT_EQ(ab, shapes_->distance(b.get(), a.get()));
                EXPECT_LE(ac, ab + bc + 1e-12);
                EXPECT_EQ(ac == 0.0, shapes_->equalStates(a.get(), c.get()));
                EXPECT_EQ(ab > 0.0, !shapes_->equalStates(a.get(), b.get()));

                // The documented metric, computed independently.
                double squared = 0.0;
                for (std::size_t i = 0; i < sections(); ++i)
                {
                    const SectionShape p = a->section(i), q = b->section(i);
                    const double w = 0.5 * std::pow(robot_.section(i).midLength(), 2);
                    squared += std::pow(p.s - q.s, 2) +
                               std::pow(w * (p.kappa * std::cos(p.phi) - q.kappa * std::cos(q.phi)), 2) +
                               std::pow(w * (p.kappa * std::sin(p.phi) - q.kappa * std::sin(q.phi)), 2);
                }
                EXPECT_NEAR(ab, std::sqrt(squared), 1e-9);
            }
        }

        TEST_P(StateSpaces, MaximumExtentIsReachedByOppositeExtremes)
        {
            ScopedState<ShapeStateSpace> shortest(shapes_), longest(shapes_);
            for (std::size_t i = 0; i < sections(); ++i)
            {
                const SectionParams &p = robot_.section(i);
                const double kappa = shapes_->limits(i).kappaBound();
                shortest->setSection(i, {p.lMin, kappa, planar() ? M_PI / 2.0 : 0.0});
                longest->setSection(i, {p.lMax, kappa, planar() ? -M_PI / 2.0 : -M_PI});
            }
            EXPECT_TRUE(shapes_->satisfiesBounds(shortest.get()));
            EXPECT_TRUE(shapes_->satisfiesBounds(longest.get()));
            EXPECT_NEAR(shapes_->distance(shortest.get(), longest.get()), shapes_->getMaximumExtent(), 1e-9);
        }

        TEST_P(StateSpaces, SerializationRoundTrips)
        {
            for (const ompl::base::StateSpacePtr &space :
                 {ompl::base::StateSpacePtr(shapes_), ompl::base::StateSpacePtr(endpoints_)})
            {
                ScopedState<> state(space), restored(space);
                const auto sampler = space->allocDefaultStateSampler();
                std::vector<char> buffer(space->getSerializationLength());
                std::vector<double> original, back;
                for (int k = 0; k < scaled(100); ++k)
                {
                    sampler->sampleUniform(state.get());
                    space->serialize(buffer.data(), state.get());
                    space->deserialize(restored.get(), buffer.data());
                    space->copyToReals(original, state.get());
                    space->copyToReals(back, restored.get());
                    EXPECT_EQ(original, back);
                    EXPECT_TRUE(space->equalStates(state.get(), restored.get()));
                }
            }
            EXPECT_EQ(shapes_->getSerializationLength(), 3 * sections() * sizeof(double));
        }

        TEST_P(StateSpaces, ShapeAndStateRoundTrip)
        {
            ScopedState<ShapeStateSpace> state(shapes_);
            for (int k = 0; k < scaled(100); ++k)
            {
                const Shape shape = randomInBounds(*shapes_, rng_);
                shapes_->fromShape(shape, state.get());
                const Shape back = shapes_->toShape(state.get());
                for (std::size_t i = 0; i < sections(); ++i)
                {
                    EXPECT_EQ(back[i].s, shape[i].s);
                    EXPECT_EQ(back[i].kappa, shape[i].kappa);
                    EXPECT_EQ(back[i].phi, shape[i].phi);
                }
            }
        }

        TEST_P(StateSpaces, EndpointAndShapeStatesRoundTrip)
        {
            ScopedState<ShapeStateSpace> shape(shapes_), back(shapes_);
            ScopedState<EndpointStateSpace> endpoint(endpoints_), again(endpoints_);
            const double scale = robot_.reach();
            for (int k = 0; k < scaled(300); ++k)
            {
                const Shape original = recoverableShape();
                shapes_->fromShape(original, shape.get());
                endpoints_->fromShapeState(shape.get(), endpoint.get());

                // The stored end-points are the world FK end-points (docs/kinematics.md §2-3), base pose included.
                const Points fk = forwardKinematics(robot_, original);
                const Points stored = endpoints_->toEndpoints(endpoint.get());
                for (std::size_t i = 0; i < sections(); ++i)
                    EXPECT_LT((stored[i] - fk[i]).norm(), 1e-12 * scale);

                std::size_t failed = sections();
                ASSERT_EQ(endpoints_->toShapeState(endpoint.get(), back.get(), &failed), IkFailure::None);
                EXPECT_LT(shapes_->distance(shape.get(), back.get()), 1e-9 * scale);
                if (planar())
                    EXPECT_TRUE(isPlanar(shapes_->toShape(back.get())));

                endpoints_->fromEndpoints(stored, again.get());
                EXPECT_LT(endpoints_->distance(endpoint.get(), again.get()), 1e-12 * scale);
            }
        }

        TEST_P(StateSpaces, EndpointIkFailuresAreReportedNotNaN)
        {
            ScopedState<EndpointStateSpace> endpoint(endpoints_);
            ScopedState<ShapeStateSpace> shape(shapes_);
            Points points = forwardKinematics(robot_, validShape());
            points.back() = points.size() == 1 ? robot_.base().translation() : points[points.size() - 2];
            endpoints_->fromEndpoints(points, endpoint.get());
            // The last end-point sits on the previous arc's end, i.e. behind the dead length (or, with
            // none, at the section's origin): never a silent shape.
            std::size_t failed = 0;
            const IkFailure failure = endpoints_->toShapeState(endpoint.get(), shape.get(), &failed);
            const bool noDeadLength = sections() == 1 || robot_.section(sections() - 2).deadLength == 0.0;
            EXPECT_EQ(failure, noDeadLength ? IkFailure::AtOrigin : IkFailure::OnNegativeAxis);
            EXPECT_EQ(failed, sections() - 1);
            EXPECT_THROW(endpoints_->toShape(endpoint.get()), IkError);

            endpoint->values[0] = std::nan("");
            EXPECT_EQ(endpoints_->toShapeState(endpoint.get(), shape.get(), &failed), IkFailure::NonFinite);
            EXPECT_EQ(failed, 0u);
        }

        TEST_P(StateSpaces, EndpointInputIsChecked)
        {
            ScopedState<EndpointStateSpace> endpoint(endpoints_);
            EXPECT_THROW(endpoints_->fromEndpoints(Points(sections() + 1), endpoint.get()), InputError);
            EXPECT_THROW(endpoints_->fromShape(Shape(sections() + 1), endpoint.get()), InputError);
            if (planar())
            {
                // A point off the base YZ plane has no planar representation.
                Points points = forwardKinematics(robot_, validShape());
                points[0] += robot_.base().rotation() * Eigen::Vector3d(1e-3, 0.0, 0.0);
                EXPECT_THROW(endpoints_->fromEndpoints(points, endpoint.get()), InputError);
            }
        }

        TEST_P(StateSpaces, ShapeSamplersStayWithinLimits)
        {
            const auto sampler = shapes_->allocDefaultStateSampler();
            ScopedState<ShapeStateSpace> centre(shapes_), sample(shapes_);
            int drawn = 0, outside = 0, outOfBounds = 0, offPlane = 0;
            const auto check = [&]
            {
                const Shape shape = shapes_->toShape(sample.get());
                ++drawn;
                outside += withinLimits(robot_, shape.data()) ? 0 : 1;
                outOfBounds += shapes_->satisfiesBounds(sample.get()) ? 0 : 1;
                offPlane += planar() && !isPlanar(shape) ? 1 : 0;
            };
            for (int k = 0; k < scaled(2000); ++k)
            {
                sampler->sampleUniform(sample.get());
                check();
                // Centres both within the limits and merely within the bounds.
                shapes_->fromShape(k % 2 ? validShape() : randomInBounds(*shapes_, rng_), centre.get());
                const double spread = std::pow(10.0, rng_.uniformReal(-1.0, 2.0)); // 0.1 … 100 cm
                sampler->sampleUniformNear(sample.get(), centre.get(), spread);
                check();
                sampler->sampleGaussian(sample.get(), centre.get(), spread);
                check();
            }
            EXPECT_EQ(outside, 0) << "of " << drawn;
            EXPECT_EQ(outOfBounds, 0) << "of " << drawn;
            EXPECT_EQ(offPlane, 0) << "of " << drawn;
        }

        TEST_P(StateSpaces, NearSamplesOfAValidCentreStayInTheBox)
        {
            const auto sampler = shapes_->allocDefaultStateSampler();
            ScopedState<ShapeStateSpace> centre(shapes_), sample(shapes_);
            for (int k = 0; k < scaled(1000); ++k)
            {
                shapes_->fromShape(validShape(), centre.get());
                const double spread = rng_.uniformReal(0.1, 20.0);
                sampler->sampleUniformNear(sample.get(), centre.get(), spread);
                for (std::size_t i = 0; i < sections(); ++i)
                {
                    const SectionShape c = centre->section(i), s = sample->section(i);
                    EXPECT_LE(std::abs(s.s - c.s), spread + 1e-9);
                    const Eigen::Vector2d db = bendingVector(s, motionMode()) - bendingVector(c, motionMode());
                    EXPECT_LE(shapes_->bendingWeight(i) * db.lpNorm<Eigen::Infinity>(), spread + 1e-9);
                }
            }
        }

        TEST_P(StateSpaces, EndpointSamplersStayWithinLimits)
        {
            const auto sampler = endpoints_->allocDefaultStateSampler();
            ScopedState<EndpointStateSpace> centre(endpoints_), sample(endpoints_);
            int drawn = 0, invalid = 0, outOfBounds = 0;
            Shape shape(sections());
            const auto check = [&]
            {
                ++drawn;
                const bool solved = endpoints_->toShape(sample.get(), shape.data()) == IkFailure::None;
                // IK∘FK loses precision near θ = 2π, so judge the actuators with a 1e-6 cm slack.
                invalid += solved && actuatorsWithin(robot_, shape, 1e-6) ? 0 : 1;
                outOfBounds += endpoints_->satisfiesBounds(sample.get()) ? 0 : 1;
            };
            ompl::base::RealVectorStateSampler box(endpoints_.get());
            for (int k = 0; k < scaled(1000); ++k)
            {
                sampler->sampleUniform(sample.get());
                check();
                // Centres: valid configurations, and arbitrary points of the bounds box.
                if (k % 2)
                    endpoints_->fromShape(validShape(), centre.get());
                else
                    box.sampleUniform(centre.get());
                const double spread = std::pow(10.0, rng_.uniformReal(-1.0, 2.0));
                sampler->sampleUniformNear(sample.get(), centre.get(), spread);
                check();
                sampler->sampleGaussian(sample.get(), centre.get(), spread);
                check();
            }
            EXPECT_EQ(invalid, 0) << "of " << drawn;
            EXPECT_EQ(outOfBounds, 0) << "of " << drawn;
        }

        /// The same random robots, planar only.
        class StateSpacesPlanar : public StateSpaces
        {
        };

        TEST_P(StateSpacesPlanar, StatesStayPlanar)
        {
            ScopedState<ShapeStateSpace> a(shapes_), b(shapes_), m(shapes_);
            ScopedState<EndpointStateSpace> endpoint(endpoints_);
            const auto endpointSampler = endpoints_->allocDefaultStateSampler();
            for (int k = 0; k < scaled(300); ++k)
            {
                shapes_->fromShape(validShape(), a.get());
                shapes_->fromShape(validShape(), b.get());
                shapes_->interpolate(a.get(), b.get(), rng_.uniform01(), m.get());
                EXPECT_TRUE(isPlanar(shapes_->toShape(m.get())));

                // enforceBounds projects an off-plane shape onto the plane.
                Shape offPlane = validShape();
                for (SectionShape &section : offPlane)
                    section.phi = rng_.uniformReal(-M_PI, M_PI);
                shapes_->fromShape(offPlane, m.get());
                shapes_->enforceBounds(m.get());
                EXPECT_TRUE(isPlanar(shapes_->toShape(m.get())));
                EXPECT_TRUE(shapes_->satisfiesBounds(m.get()));

                // End-point samples lie in the base YZ plane and solve to planar shapes.
                endpointSampler->sampleUniform(endpoint.get());
                for (const Eigen::Vector3d &p : endpoints_->toEndpoints(endpoint.get()))
                    EXPECT_LT(std::abs((robot_.base().inverse() * p).x()), 1e-9);
                EXPECT_TRUE(isPlanar(endpoints_->toShape(endpoint.get())));
            }
        }

        TEST_P(StateSpaces, DefaultProjectionsAreTheTipPosition)
        {
            ASSERT_TRUE(shapes_->hasDefaultProjection());
            ASSERT_TRUE(endpoints_->hasDefaultProjection());
            const auto shapeProjection = shapes_->getDefaultProjection();
            const auto endpointProjection = endpoints_->getDefaultProjection();
            const unsigned int dimension = planar() ? 2 : 3;
            ASSERT_EQ(shapeProjection->getDimension(), dimension);
            ASSERT_EQ(endpointProjection->getDimension(), dimension);
            for (unsigned int k = 0; k < dimension; ++k)
                EXPECT_GT(shapeProjection->getCellSizes(k), 0.0);

            ScopedState<ShapeStateSpace> shape(shapes_);
            ScopedState<EndpointStateSpace> endpoint(endpoints_);
            Eigen::VectorXd fromShape(dimension), fromEndpoint(dimension);
            for (int k = 0; k < scaled(50); ++k)
            {
                const Shape configuration = validShape();
                shapes_->fromShape(configuration, shape.get());
                endpoints_->fromShape(configuration, endpoint.get());
                shapeProjection->project(shape.get(), fromShape);
                endpointProjection->project(endpoint.get(), fromEndpoint);
                const Eigen::Vector3d tip = forwardKinematics(robot_, configuration).back();
                const Eigen::Vector3d expected = planar() ? robot_.base().inverse() * tip : tip;
                EXPECT_LT((fromShape - expected.tail(dimension)).norm(), 1e-9);
                EXPECT_LT((fromEndpoint - expected.tail(dimension)).norm(), 1e-9);
            }
        }

        std::string caseName(const ::testing::TestParamInfo<StateSpaces::ParamType> &info)
        {
            return std::to_string(std::get<0>(info.param)) + "Sections" +
                   (std::get<1>(info.param) == MotionMode::PlanarYZ ? "Planar" : "Spatial");
        }

        INSTANTIATE_TEST_SUITE_P(RandomRobots, StateSpaces,
                                 ::testing::Combine(::testing::Range(1, 7),
                                                    ::testing::Values(MotionMode::Spatial, MotionMode::PlanarYZ)),
                                 caseName);
        INSTANTIATE_TEST_SUITE_P(RandomRobots, StateSpacesPlanar,
                                 ::testing::Combine(::testing::Range(1, 7), ::testing::Values(MotionMode::PlanarYZ)),
                                 caseName);

        TEST(StateSpacesShape, SpecInterpolationCanLeaveTheLimitsWhenLengthChanges)
        {
            // docs/path-measures.md says (κ cos φ, κ sin φ)-with-s-linear interpolation keeps the actuators within
            // limits; the product rule above says otherwise once s changes. OctArm's base section
            // (l_min 28, l_max 42, d 3): A straight at s = 42 (all actuators 42); B at s = 36, φ = −π/2
            // with actuators (41.8, 33.1, 33.1), i.e. g_1 = 41.8/36. Both are valid; halfway s = 39 and
            // g_1 = (1 + 41.8/36)/2, so the first actuator is 39·77.8/72 ≈ 42.142 > l_max.
            const Robot robot("base", {octArm().section(0)});
            ShapeStateSpace space(robot);
            space.setInterpolation(ShapeInterpolation::BendingVector);
            const JonesLimits &limits = space.limits(0);
            const SectionShape straight{42.0, 0.0, 0.0}, bent{36.0, (41.8 / 36.0 - 1.0) / 3.0, -M_PI / 2.0};
            ASSERT_TRUE(limits.contains(straight));
            ASSERT_TRUE(limits.contains(bent));
            EXPECT_NEAR(limits.actuatorLengths(bent)[0], 41.8, 1e-12);
            EXPECT_NEAR(limits.actuatorLengths(bent)[1], 33.1, 1e-12);

            ompl::base::State *a = space.allocState(), *b = space.allocState(), *m = space.allocState();
            space.fromShape({straight}, a);
            space.fromShape({bent}, b);
            space.interpolate(a, b, 0.5, m);
            const SectionShape half = space.toShape(m)[0];
            EXPECT_NEAR(limits.actuatorLengths(half)[0], 39.0 * 77.8 / 72.0, 1e-12);
            EXPECT_FALSE(limits.contains(half));
            for (ompl::base::State *state : {a, b, m})
                space.freeState(state);
        }

        TEST(StateSpacesEndpoint, ShapesBeyondAFullTurnComeBackAFullCircleShorter)
        {
            // OctArm's tip may curl past θ = 2π within its limits; its end-point is then that of the
            // arc with one full circle (2π/κ of length) removed, which is all IK can return.
            const Robot robot("tip", {octArm().section(2)});
            const EndpointStateSpace space(robot);
            const SectionShape curled{39.5, 7.0 / 39.5, -M_PI / 2.0};
            ASSERT_TRUE(space.shapeSpace().limits(0).contains(curled));
            EXPECT_FALSE(EndpointStateSpace::ikRecovers(curled));
            ompl::base::State *state = space.allocState();
            space.fromShape({curled}, state);
            const SectionShape back = space.toShape(state)[0];
            EXPECT_NEAR(back.s, curled.s - 2.0 * M_PI / curled.kappa, 1e-9);
            EXPECT_NEAR(back.kappa, curled.kappa, 1e-12);
            EXPECT_NEAR(back.phi, curled.phi, 1e-12);
            space.freeState(state);
        }

        TEST(StateSpacesShape, StraightStatesDifferingOnlyInPhiAreEqual)
        {
            const ShapeStateSpace space(octArm());
            ompl::base::State *a = space.allocState(), *b = space.allocState();
            space.fromShape({{30.0, 0.0, 0.3}, {30.0, 0.02, 1.0}, {40.0, 0.0, -2.0}}, a);
            space.fromShape({{30.0, 0.0, -1.7}, {30.0, 0.02, 1.0}, {40.0, 0.0, 3.0}}, b);
            EXPECT_TRUE(space.equalStates(a, b));
            EXPECT_EQ(space.distance(a, b), 0.0);
            // A hair of curvature makes φ count again.
            space.fromShape({{30.0, 1e-9, 0.3}, {30.0, 0.02, 1.0}, {40.0, 0.0, -2.0}}, a);
            space.fromShape({{30.0, 1e-9, -1.7}, {30.0, 0.02, 1.0}, {40.0, 0.0, 3.0}}, b);
            EXPECT_FALSE(space.equalStates(a, b));
            EXPECT_GT(space.distance(a, b), 0.0);
            space.freeState(a);
            space.freeState(b);
        }

        TEST(StateSpacesShape, InterpolationThroughStraightKeepsAConvention)
        {
            ShapeStateSpace spatial(octArm()), planar(octArm(), MotionMode::PlanarYZ);
            spatial.setInterpolation(ShapeInterpolation::BendingVector);
            planar.setInterpolation(ShapeInterpolation::BendingVector);
            ompl::base::State *a = spatial.allocState(), *b = spatial.allocState(), *m = spatial.allocState();
            // Both straight: the bending vector stays exactly 0 and φ comes from `from`.
            spatial.fromShape({{30.0, 0.0, 1.0}, {30.0, 0.0, 1.0}, {40.0, 0.0, 1.0}}, a);
            spatial.fromShape({{40.0, 0.0, -2.0}, {40.0, 0.0, -2.0}, {50.0, 0.0, -2.0}}, b);
            spatial.interpolate(a, b, 0.5, m);
            EXPECT_EQ(spatial.toShape(m)[0].kappa, 0.0);
            EXPECT_EQ(spatial.toShape(m)[0].phi, 1.0);
            EXPECT_EQ(spatial.toShape(m)[0].s, 35.0);
            // Planar: bending up to bending down passes straight at the midpoint, keeping from's side.
            planar.fromShape({{30.0, 0.02, M_PI / 2.0}, {30.0, 0.02, -M_PI / 2.0}, {40.0, 0.01, M_PI / 2.0}}, a);
            planar.fromShape({{30.0, 0.02, -M_PI / 2.0}, {30.0, 0.02, M_PI / 2.0}, {40.0, 0.03, -M_PI / 2.0}}, b);
            planar.interpolate(a, b, 0.5, m);
            const Shape half = planar.toShape(m);
            EXPECT_EQ(half[0].kappa, 0.0);
            EXPECT_EQ(half[0].phi, M_PI / 2.0);
            EXPECT_EQ(half[1].phi, -M_PI / 2.0);
            EXPECT_NEAR(half[2].kappa, 0.01, 1e-17);
            EXPECT_EQ(half[2].phi, -M_PI / 2.0);
            for (ompl::base::State *state : {a, b, m})
                spatial.freeState(state);
        }

        TEST(StateSpacesShape, EnforceBoundsKnownValues)
        {
            const Robot robot = octArm();
            const ShapeStateSpace spatial(robot), planar(robot, MotionMode::PlanarYZ);
            ompl::base::State *state = spatial.allocState();

            spatial.fromShape({{50.0, -0.01, 0.5}, {20.0, 1.0, 7.0}, {40.0, 0.0, M_PI}}, state);
            EXPECT_FALSE(spatial.satisfiesBounds(state));
            spatial.enforceBounds(state);
            EXPECT_TRUE(spatial.satisfiesBounds(state));
            const Shape fixed = spatial.toShape(state);
            EXPECT_EQ(fixed[0].s, 42.0);
            EXPECT_EQ(fixed[0].kappa, 0.01);
            EXPECT_NEAR(fixed[0].phi, 0.5 - M_PI, 1e-15); // −κ bends towards φ + π
            EXPECT_EQ(fixed[1].s, 26.5);
            EXPECT_EQ(fixed[1].kappa, spatial.limits(1).kappaBound());
            EXPECT_NEAR(fixed[1].phi, 7.0 - 2.0 * M_PI, 1e-15);
            EXPECT_EQ(fixed[2].phi, -M_PI);

            // Planar: the orthogonal projection onto the YZ plane, κ sin φ as signed curvature.
            planar.fromShape({{30.0, 0.1, M_PI / 6.0}, {30.0, 0.1, -M_PI / 2.0}, {40.0, 0.0, 0.0}}, state);
            EXPECT_FALSE(planar.satisfiesBounds(state));
            planar.enforceBounds(state);
            const Shape projected = planar.toShape(state);
            EXPECT_NEAR(projected[0].kappa, 0.05, 1e-15);
            EXPECT_EQ(projected[0].phi, M_PI / 2.0);
            EXPECT_EQ(projected[1].phi, -M_PI / 2.0);
            EXPECT_EQ(projected[2].phi, M_PI / 2.0);
            EXPECT_TRUE(planar.satisfiesBounds(state));
            spatial.freeState(state);
        }

        TEST(StateSpacesShape, MetricScaleMatchesTheTipsSidewaysMotion)
        {
            // w = s_mid²/2: at s = s_mid a small κ moves the end-point sideways by about w·κ.
            const Robot robot("one", {octArm().section(2)});
            const ShapeStateSpace space(robot);
            const double s = robot.section(0).midLength(), kappa = 1e-4;
            EXPECT_EQ(space.bendingWeight(0), 0.5 * s * s);
            ompl::base::State *straight = space.allocState(), *bent = space.allocState();
            space.fromShape({{s, 0.0, 0.0}}, straight);
            space.fromShape({{s, kappa, 0.0}}, bent);
            const double sideways = sectionEndpoint({s, kappa, 0.0}).x();
            EXPECT_NEAR(space.distance(straight, bent) / sideways, 1.0, 1e-3);
            space.freeState(straight);
            space.freeState(bent);
        }
    } // namespace
} // namespace crplan
