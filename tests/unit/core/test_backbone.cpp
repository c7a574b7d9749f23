// Points along the arm's backbone (docs/kinematics.md §2-3 "Sampling the body"): counts, ownership, and agreement
// with forward kinematics and the section frames.
#include "Randomized.hpp"
#include "Robots.hpp"

#include "crplan/core/BackboneSampler.hpp"
#include "crplan/core/detail/SampleBatch.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/base/ShapeSampling.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace crplan
{
    namespace
    {
        using test::octArm;

        /// Index in Backbone::points of arc sample j (1..m) of section i; the dead-length midpoint
        /// and end follow at j = m + 1 and m + 2.
        std::size_t pointIndex(const BackboneSampler &sampler, std::size_t section, unsigned j)
        {
            return 1 + section * sampler.pointsPerSection() + (j - 1);
        }
    } // namespace

    TEST(BackboneSampler, CountsAndOwnership)
    {
        ompl::RNG rng(31);
        for (const unsigned m : {1u, 2u, 16u, 33u})
        {
            const BackboneSampler sampler(m);
            EXPECT_EQ(sampler.samplesPerSection(), m);
            EXPECT_EQ(sampler.pointsPerSection(), m + 2);
            const Robot robot = test::randomRobot(rng);
            const Backbone b = sampler.sample(robot, sampleShape(robot, rng));
            const std::size_t n = robot.size();
            ASSERT_EQ(b.points.size(), 1 + n * (m + 2));
            ASSERT_EQ(b.section.size(), b.points.size());
            EXPECT_EQ(b.segments(), n * (m + 2));
            for (std::size_t i = 0; i < n; ++i)
                for (unsigned j = 1; j <= m + 2; ++j)
                    EXPECT_EQ(b.section[pointIndex(sampler, i, j)], i);
        }
        EXPECT_EQ(Backbone{}.segments(), 0u);
        EXPECT_THROW(BackboneSampler(0), InputError);
    }

    TEST(BackboneSampler, AgreesWithForwardKinematicsAndFrames)
    {
        // points[0] is the base origin, arc sample m of section i its FK end-point, and the
        // dead length's end the next section's base.
        ompl::RNG rng(32);
        const BackboneSampler sampler; // m = 16, the thesis' choice
        for (int n = 0; n < 500; ++n)
        {
            const Robot robot = n == 0 ? octArm() : test::randomRobot(rng);
            const Shape shape = sampleShape(robot, rng);
            const Backbone b = sampler.sample(robot, shape);
            const Points fk = forwardKinematics(robot, shape);
            const auto frames = sectionFrames(robot, shape);
            const unsigned m = sampler.samplesPerSection();
            EXPECT_EQ(b.points[0], robot.base().translation());
            for (std::size_t i = 0; i < robot.size(); ++i)
            {
                const double dead = robot.section(i).deadLength;
                EXPECT_LE((b.points[pointIndex(sampler, i, m)] - fk[i]).norm(), 1e-12);
                EXPECT_LE((b.points[pointIndex(sampler, i, m + 2)] - frames[i].deadEnd.p).norm(), 1e-12);
                if (i + 1 < robot.size())
                    EXPECT_EQ(frames[i].deadEnd.p, frames[i + 1].base.p);
                EXPECT_LE((b.points[pointIndex(sampler, i, m + 1)] - frames[i].arcEnd.apply({0, 0, dead / 2})).norm(),
                          1e-12);
                // Arc samples are the section's own points at t = j/m, placed by its base frame.
                const unsigned j = 1 + unsigned(rng.uniformInt(0, int(m) - 1));
                const Eigen::Vector3d expected = frames[i].base.apply(sectionPoint(shape[i], double(j) / m));
                EXPECT_LE((b.points[pointIndex(sampler, i, j)] - expected).norm(), 1e-12);
            }
        }
    }

    TEST(BackboneSampler, BendsFromTheIkGiveTheSameBody)
    {
        // The potentials sample the body with the bends the IK reads off the end-points (no
        // trigonometry); that body is the one sampled from the shape, to rounding, and the limits
        // judge the shape the same way with those bends.
        ompl::RNG rng(33);
        const BackboneSampler sampler;
        for (int n = 0; n < 500; ++n)
        {
            const Robot robot = n == 0 ? octArm() : test::randomRobot(rng);
            Shape shape = sampleShape(robot, rng);
            if (n % 5 == 1)
                shape[0].kappa = 0.0; // straight: the IK's bend is the identity whatever φ
            const Points xyz = forwardKinematics(robot, shape);
            Shape solved(robot.size());
            std::vector<SectionBend> bends(robot.size());
            ASSERT_EQ(inverseKinematics(robot, xyz.data(), solved.data(), nullptr, shape.data(), {}, bends.data()),
                      IkFailure::None);
            Backbone viaIk;
            sampler.sample(robot, solved.data(), viaIk, bends.data());
            const Backbone viaShape = sampler.sample(robot, shape);
            ASSERT_EQ(viaIk.points.size(), viaShape.points.size());
            for (std::size_t k = 0; k < viaIk.points.size(); ++k)
                ASSERT_LE((viaIk.points[k] - viaShape.points[k]).norm(), 1e-9) << "robot " << n << " point " << k;
            for (std::size_t i = 0; i < robot.size(); ++i)
            {
                EXPECT_LE((sectionRotation(bends[i]) - sectionRotation(solved[i])).norm(), 1e-12);
                const JonesLimits limits(robot.section(i));
                EXPECT_EQ(limits.contains(solved[i], bends[i]), limits.contains(solved[i]));
            }
        }
    }

    TEST(BackboneSampler, SectionsSideBySideEqualOneAtATime)
    {
        // sampleSections (a prefix's siblings in vector lanes) gives each lane the samples
        // sampleSectionAt gives that section alone, to the bit, for 1 to 32 lanes.
        ompl::RNG rng(35);
        for (const unsigned m : {1u, 5u, 16u})
        {
            const BackboneSampler sampler(m);
            SampleBatch batch(sampler.pointsPerSection() + 1);
            for (std::size_t lanes = 1; lanes <= SampleBatch::kMaxLanes; ++lanes)
            {
                const SectionParams params = test::randomSectionParams(rng);
                const JonesLimits limits(params);
                const Eigen::Quaterniond turn = Eigen::Quaterniond::UnitRandom();
                const Frame base{turn.toRotationMatrix(), Eigen::Vector3d::Random() * 50.0};
                std::vector<SectionShape> shapes(lanes);
                std::vector<SectionBend> bends(lanes);
                for (std::size_t l = 0; l < lanes; ++l)
                {
                    shapes[l] = sampleSection(limits, rng, MotionMode::Spatial);
                    if (l % 7 == 3)
                        shapes[l].kappa = 0.0;
                    bends[l] = sectionBend(shapes[l]);
                }
                sampler.sampleSections(shapes.data(), bends.data(), lanes, params.deadLength, base, batch);
                ASSERT_EQ(batch.lanes(), lanes);
                Points alone(sampler.pointsPerSection());
                for (std::size_t l = 0; l < lanes; ++l)
                {
                    sampler.sampleSectionAt(shapes[l], bends[l], params.deadLength, base, alone.data());
                    EXPECT_EQ(batch.point(0, l), base.p);
                    for (unsigned j = 0; j < sampler.pointsPerSection(); ++j)
                        ASSERT_EQ(batch.point(j + 1, l), alone[j]) << "m " << m << ", lane " << l << " of " << lanes
                                                                   << ", sample " << j;
                }
            }
        }
    }

    TEST(BackboneSampler, StraightOctArmLiesOnTheZAxis)
    {
        // Start configuration of docs/experiment.md: sections 30, 30, 35 with dead lengths 6, 6, 4.
        const Robot robot = octArm();
        const BackboneSampler sampler(4);
        const Backbone b = sampler.sample(robot, {{30, 0, 0}, {30, 0, 0}, {35, 0, 0}});
        const double expectedZ[] = {0,                                  //
                                    7.5,   15,   22.5,  30,  33,  36,   // section 1
                                    43.5,  51,   58.5,  66,  69,  72,   // section 2
                                    80.75, 89.5, 98.25, 107, 109, 111}; // section 3
        ASSERT_EQ(b.points.size(), std::size(expectedZ));
        for (std::size_t k = 0; k < b.points.size(); ++k)
        {
            EXPECT_EQ(b.points[k].x(), 0.0) << k;
            EXPECT_EQ(b.points[k].y(), 0.0) << k;
            EXPECT_DOUBLE_EQ(b.points[k].z(), expectedZ[k]) << k;
        }
    }

    TEST(BackboneSampler, FollowsTheBasePose)
    {
        // Moving the base moves every sample rigidly.
        ompl::RNG rng(33);
        Robot robot = octArm();
        const Shape shape = sampleShape(robot, rng);
        const BackboneSampler sampler;
        const Backbone atOrigin = sampler.sample(robot, shape);
        const BasePose pose = test::randomBasePose(rng);
        robot.setBasePose(pose);
        Backbone moved;
        sampler.sample(robot, shape.data(), moved);
        ASSERT_EQ(moved.points.size(), atOrigin.points.size());
        const Eigen::Isometry3d T = pose.transform();
        for (std::size_t k = 0; k < moved.points.size(); ++k)
            EXPECT_LE((moved.points[k] - T * atOrigin.points[k]).norm(), 1e-12) << k;
        EXPECT_LE((moved.points[0] - pose.position).norm(), 1e-15);
    }

    TEST(BackboneSampler, ReusesStorageAcrossRobots)
    {
        ompl::RNG rng(34);
        const BackboneSampler sampler(8);
        Backbone b;
        for (int n = 0; n < 20; ++n)
        {
            const Robot robot = test::randomRobot(rng);
            const Shape shape = sampleShape(robot, rng);
            sampler.sample(robot, shape.data(), b);
            const Backbone fresh = sampler.sample(robot, shape);
            ASSERT_EQ(b.points.size(), fresh.points.size());
            for (std::size_t k = 0; k < b.points.size(); ++k)
            {
                EXPECT_EQ(b.points[k], fresh.points[k]);
                EXPECT_EQ(b.section[k], fresh.section[k]);
            }
        }
        EXPECT_THROW(sampler.sample(octArm(), Shape(2)), InputError);
    }
} // namespace crplan
