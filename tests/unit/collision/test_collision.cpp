// CollisionWorld: known clearances for every obstacle type, the analytic path against FCL and
// against distances computed independently here, voxelised primitives, threads, odd inputs.
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/detail/SampleBatch.hpp"

#include "crplan/collision/detail/AnalyticDistance.hpp"
#include "crplan/collision/detail/CapsuleChain.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/collision/detail/FclGeometry.hpp"
#include "crplan/scene/ObstacleGeometry.hpp"
#include "crplan/collision/detail/PrimitiveObstacle.hpp"
#include "crplan/base/ShapeSampling.hpp"

#include "Obstacles.hpp"
#include "Randomized.hpp"
#include "Scenes.hpp"

#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <thread>

namespace crplan
{
    namespace
    {
        constexpr double inf = std::numeric_limits<double>::infinity();
        const double pi = std::acos(-1.0);

        using test::box;
        using test::capsule;
        using test::cubeMesh;
        using test::cylinder;
        using test::octArm;
        using test::octomapObstacle;
        using test::pipe;
        using test::sceneWith;
        using test::sphere;
        using test::voxelCube;
        using test::voxelise;

        /// The thesis start (docs/experiment.md): straight, tip dead-length end at z = 111.
        const Shape straight{{30, 0, 0}, {30, 0, 0}, {35, 0, 0}};

        const BodyOptions viaFcl{16, false, false};

        struct KnownCase
        {
            const char *what;
            Obstacle obstacle;
            double clearance; ///< of the straight start; 0: in contact
        };

        /// One free and one colliding placement per obstacle type; the straight arm's backbone is
        /// the z axis from 0 to 111 and its radius 4.5.
        std::vector<KnownCase> knownCases()
        {
            const double r = 4.5;
            return {
                {"infinite cylinder, free", pipe(), 30 - 8.5 - r},
                {"infinite cylinder, contact", cylinder({0, 5, 80}, {1, 1, 0}, 8.5), 0},
                {"finite cylinder, side", cylinder({0, -30, 80}, {1, 0, 0}, 8.5, 20), 30 - 8.5 - r},
                {"finite cylinder, end cap", cylinder({40, 0, 80}, {1, 0, 0}, 5, 20), 30 - r},
                {"finite cylinder, rim", cylinder({20, 0, 120}, {0, 0, 1}, 5, 10), std::hypot(15.0, 4.0) - r},
                {"finite cylinder, contact", cylinder({0, 0, 60}, {0, 1, 1}, 3, 10), 0},
                {"rotated box, corner", box({20, 0, 50}, {10, 10, 10}, pi / 4), 20 - 5 * std::sqrt(2.0) - r},
                {"rotated box, contact", box({0, 0, 50}, {10, 10, 10}, 0.3), 0},
                {"sphere, free", sphere({20, 0, 50}, 5), 20 - 5 - r},
                {"sphere, beyond the tip", sphere({0, 0, 130}, 5), 130 - 111 - 5 - r},
                {"sphere, contact", sphere({6, 0, 50}, 2), 0},
                {"capsule, free", capsule({20, -10, 50}, {20, 10, 50}, 3), 20 - 3 - r},
                {"capsule, contact", capsule({-10, 0, 50}, {10, 0, 50}, 3), 0},
                {"capsule with a == b", capsule({20, 0, 50}, {20, 0, 50}, 5), 20 - 5 - r},
                {"cube mesh, free", cubeMesh({20, 0, 50}, 10), 15 - r},
                {"cube mesh, contact", cubeMesh({0, 3, 50}, 10), 0},
                {"octomap cube, free", octomapObstacle(voxelCube(), 100), 15 - r},
                {"octomap cube, contact",
                 octomapObstacle(voxelCube(), 100, Eigen::Isometry3d(Eigen::Translation3d(-18, 0, 0))), 0},
            };
        }

        // --- independent distances for the agreement test (not the library's formulas) ---

        /// Distance from point p to segment [a, b] in the plane.
        double planarPointSegment(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            const Eigen::Vector2d ab = b - a;
            const double len2 = ab.squaredNorm();
            double t = len2 == 0.0 ? 0.0 : (p - a).dot(ab) / len2;
            t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
            return (a + t * ab - p).norm();
        }

        /// Distance in space from point p to segment [a, b], by the three cases of where the foot lies.
        double spatialPointSegment(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
        {
            const Eigen::Vector3d ab = b - a;
            if ((p - a).dot(ab) <= 0.0)
                return (p - a).norm();
            if ((p - b).dot(ab) >= 0.0)
                return (p - b).norm();
            return ab.cross(p - a).norm() / ab.norm();
        }
    } // namespace

    TEST(CollisionCapsuleChain, FollowsTheArcsOfEquation33)
    {
        // The chain's points are eq. 33 at t = j/m in each section's frame (from the frames of the
        // forward kinematics), then the dead length's midpoint and end; radii per owning section.
        const Robot robot = octArm();
        const unsigned m = 16;
        detail::CapsuleChain chain(robot, m);
        ompl::RNG rng(17);
        double worst = 0.0;
        for (std::size_t n = 0; n < test::trials(2000); ++n)
        {
            const Shape shape = sampleShape(robot, rng);
            chain.update(robot, shape.data());
            const auto frames = sectionFrames(robot, shape);
            ASSERT_EQ(chain.size(), robot.size() * (m + 2));
            EXPECT_EQ(chain.start(0), robot.base().translation());
            for (std::size_t i = 0; i < robot.size(); ++i)
            {
                const std::size_t first = i * (m + 2);
                for (unsigned j = 1; j <= m; ++j)
                    worst = std::max(
                        worst, (chain.end(first + j - 1) - frames[i].base.apply(sectionPoint(shape[i], double(j) / m)))
                                   .norm());
                const double dead = robot.section(i).deadLength;
                const Eigen::Vector3d tangent = frames[i].arcEnd.R.col(2);
                worst = std::max(worst, (chain.end(first + m) - (frames[i].arcEnd.p + 0.5 * dead * tangent)).norm());
                worst = std::max(worst, (chain.end(first + m + 1) - frames[i].deadEnd.p).norm());
                EXPECT_EQ(chain.section(first), i);
                EXPECT_EQ(chain.radius(first + m + 1), robot.section(i).radius);
            }
        }
        EXPECT_LT(worst, 1e-10);
    }

    TEST(CollisionWorld, ThesisStartClearsThePipeBy17)
    {
        // docs/experiment.md: the straight backbone passes z = 80 at y = 0, 30 from the axis; 30 − 8.5 − 4.5.
        for (const BodyOptions &options : {BodyOptions{}, viaFcl})
        {
            const CollisionWorld world(sceneWith({pipe()}), options);
            EXPECT_FALSE(world.inCollision(straight.data()));
            EXPECT_NEAR(world.clearance(straight.data()), 17.0, options.analyticDistances ? 1e-12 : 1e-5);
        }
    }

    TEST(CollisionWorld, KnownClearanceForEveryObstacleType)
    {
        for (const auto &known : knownCases())
            for (const BodyOptions &options : {BodyOptions{}, viaFcl})
            {
                SCOPED_TRACE(std::string(known.what) + (options.analyticDistances ? " (analytic)" : " (FCL)"));
                const CollisionWorld world(sceneWith({known.obstacle}), options);
                const double clearance = world.clearance(straight.data());
                double single = -1.0;
                world.obstacleClearances(straight.data(), &single);
                EXPECT_EQ(world.inCollision(straight.data()), known.clearance == 0.0);
                EXPECT_NEAR(clearance, known.clearance, options.analyticDistances ? 1e-9 : 1e-4);
                EXPECT_NEAR(single, clearance, options.analyticDistances ? 0.0 : 1e-6);
            }
    }

    TEST(CollisionWorld, ClearanceMatchesIndependentDistancesOnRandomShapes)
    {
        // Pipe along x (docs/experiment.md): in the YZ plane the axis is the point (−30, 80). Sphere: 3D point.
        const Obstacle ball = sphere({25, 10, 60}, 7);
        const Robot robot = octArm();
        const CollisionWorld world(sceneWith({pipe(), ball}));
        const BackboneSampler sampler(16);
        ompl::RNG rng(7);
        const std::size_t count = test::trials(10000);
        unsigned contacts = 0;
        for (unsigned i = 0; i < count; ++i)
        {
            const Shape shape = sampleShape(robot, rng);
            const Backbone backbone = sampler.sample(robot, shape);
            double toPipe = inf, toBall = inf;
            for (std::size_t k = 0; k + 1 < backbone.points.size(); ++k)
            {
                const Eigen::Vector3d &a = backbone.points[k], &b = backbone.points[k + 1];
                // Arc chords (the first 16 of a section's 18 segments) are grown by their sagitta.
                const SectionShape &section = shape[backbone.section[k + 1]];
                const double sagitta =
                    k % 18 < 16 && section.kappa > 0.0 ? (1 - std::cos(section.theta() / 32)) / section.kappa : 0.0;
                const double r = robot.section(backbone.section[k + 1]).radius + sagitta;
                toPipe = std::min(toPipe, planarPointSegment({-30, 80}, a.tail<2>(), b.tail<2>()) - 8.5 - r);
                toBall = std::min(toBall, spatialPointSegment(ball.center, a, b) - 7 - r);
            }
            toPipe = std::max(toPipe, 0.0);
            toBall = std::max(toBall, 0.0);
            double got[2];
            world.obstacleClearances(shape.data(), got);
            ASSERT_NEAR(got[0], toPipe, 1e-6) << "shape " << i;
            ASSERT_NEAR(got[1], toBall, 1e-6) << "shape " << i;
            ASSERT_NEAR(world.clearance(shape.data()), std::min(toPipe, toBall), 1e-6);
            ASSERT_EQ(world.inCollision(shape.data()), std::min(toPipe, toBall) == 0.0);
            contacts += std::min(toPipe, toBall) == 0.0;
        }
        // Both outcomes must be exercised for the comparison to mean anything.
        EXPECT_GT(contacts, count / 20);
        EXPECT_LT(contacts, count - count / 20);
    }

    TEST(CollisionAnalyticDistance, AgreesWithFclOnRandomSegments)
    {
        // Each primitive against an FCL capsule of radius r: FCL's distance is the analytic one − r.
        const std::vector<Obstacle> primitives = {cylinder({3, -2, 1}, {1, 2, 3}, 4, inf),
                                                  cylinder({3, -2, 1}, {1, 2, 3}, 4, 9), box({1, 2, 3}, {8, 3, 5}, 0.7),
                                                  sphere({-2, 1, 4}, 5), capsule({-5, 0, 2}, {4, 6, -3}, 2.5)};
        const Eigen::AlignedBox3d clip(Eigen::Vector3d::Constant(-200), Eigen::Vector3d::Constant(200));
        ompl::RNG rng(11);
        const double r = 1.5;
        for (const auto &primitive : primitives)
        {
            const bool infinite = primitive.type == Obstacle::Type::Cylinder && !std::isfinite(primitive.length);
            SCOPED_TRACE(describeObstacle(primitive) + (infinite ? " (infinite)" : ""));
            const detail::PrimitiveObstacle analytic(primitive, 0);
            const auto reference = detail::fclObject(primitive, clip);
            unsigned contacts = 0;
            const std::size_t count = test::trials(3000);
            for (std::size_t i = 0; i < count; ++i)
            {
                const Eigen::Vector3d a(rng.uniformReal(-15, 15), rng.uniformReal(-15, 15), rng.uniformReal(-15, 15));
                const Eigen::Vector3d b =
                    a + 6.0 * Eigen::Vector3d(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
                const Eigen::Vector3d axis = b - a;
                fcl::Transform3d pose = fcl::Transform3d::Identity();
                pose.translation() = 0.5 * (a + b);
                pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
                const fcl::CollisionObjectd body(std::make_shared<fcl::Capsuled>(r, axis.norm()), pose);
                const double expected = std::max(0.0, analytic.distance(a, b) - r);
                const double got = detail::fclDistance(body, *reference);
                contacts += expected == 0.0;
                if (expected > 1e-3) // GJK's tolerance on distances, relative to the 1e-6 it is given
                {
                    ASSERT_NEAR(got, expected, 2e-5 * std::max(1.0, expected)) << "segment " << i;
                    ASSERT_FALSE(detail::fclCollide(body, *reference)) << "segment " << i;
                }
                else if (expected == 0.0 && analytic.distance(a, b) < r - 1e-3)
                    ASSERT_TRUE(detail::fclCollide(body, *reference)) << "segment " << i;
            }
            EXPECT_GT(contacts, count / 100);
        }
    }

    TEST(CollisionWorld, AnalyticPathAgreesWithFclOnRandomShapes)
    {
        std::vector<Obstacle> obstacles = {
            pipe(),
            cylinder({30, 20, 60}, {0, 1, 0.3}, 6, 30),
            box({-35, 10, 70}, {20, 15, 10}, 0.4),
            sphere({10, 40, 90}, 12),
            capsule({-20, -40, 40}, {20, -50, 100}, 5),
            octomapObstacle(voxelCube(), 100, Eigen::Isometry3d(Eigen::Translation3d(10, 20, 10)))};
        const Scene scene = sceneWith(obstacles);
        const CollisionWorld analytic(scene), reference(scene, viaFcl);
        const Robot robot = octArm();
        ompl::RNG rng(3);
        unsigned collisions = 0;
        const std::size_t count = test::trials(1000);
        for (unsigned i = 0; i < count; ++i)
        {
            const Shape shape = sampleShape(robot, rng);
            std::vector<double> fast(obstacles.size()), slow(obstacles.size());
            analytic.obstacleClearances(shape.data(), fast.data());
            reference.obstacleClearances(shape.data(), slow.data());
            for (std::size_t j = 0; j < obstacles.size(); ++j)
                ASSERT_NEAR(fast[j], slow[j], 1e-4 * std::max(1.0, fast[j])) << "shape " << i << " obstacle " << j;
            const double clearance = analytic.clearance(shape.data());
            ASSERT_NEAR(reference.clearance(shape.data()), clearance, 1e-4 * std::max(1.0, clearance));
            const bool hit = analytic.inCollision(shape.data());
            if (clearance > 1e-4 || hit)
                ASSERT_EQ(reference.inCollision(shape.data()), hit) << "shape " << i;
            collisions += hit;
        }
        EXPECT_GT(collisions, count / 20);
        EXPECT_LT(collisions, count - count / 20);
    }

    TEST(CollisionWorld, LanesOfABatchAreMeasuredAsOneAtATime)
    {
        // lowerObstacleClearances over a batch of sibling sections (vector lanes) lowers each
        // lane's clearances as measuring that lane alone does, to the bit, for every primitive.
        const std::vector<Obstacle> obstacles = {pipe(), cylinder({30, 20, 60}, {0, 1, 0.3}, 6, 30),
                                                 box({-35, 10, 70}, {20, 15, 10}, 0.4), sphere({10, 40, 90}, 12),
                                                 capsule({-20, -40, 40}, {20, -50, 100}, 5)};
        const CollisionWorld world(sceneWith(obstacles));
        const Robot robot = octArm();
        const BackboneSampler sampler(world.options().samplesPerSection);
        const std::size_t o = obstacles.size();
        SampleBatch batch(sampler.pointsPerSection() + 1), alone;
        ompl::RNG rng(6);
        for (int n = 0; n < 200; ++n)
        {
            const std::size_t lanes = std::size_t(rng.uniformInt(1, int(SampleBatch::kMaxLanes)));
            const std::size_t i = std::size_t(rng.uniformInt(0, int(robot.size()) - 1));
            const Frame base{
                Eigen::Quaterniond::UnitRandom().toRotationMatrix(),
                Eigen::Vector3d(rng.uniformReal(-40, 40), rng.uniformReal(-40, 40), rng.uniformReal(0, 90))};
            std::vector<SectionShape> shapes(lanes);
            std::vector<SectionBend> bends(lanes);
            for (std::size_t l = 0; l < lanes; ++l)
            {
                shapes[l] = sampleSection(JonesLimits(robot.section(i)), rng, MotionMode::Spatial);
                bends[l] = sectionBend(shapes[l]);
            }
            sampler.sampleSections(shapes.data(), bends.data(), lanes, robot.section(i).deadLength, base, batch);
            // Each lane starts from its own earlier minima, some already small.
            std::vector<double> together(lanes * o);
            for (double &c : together)
                c = rng.uniform01() < 0.2 ? rng.uniformReal(0, 5) : inf;
            const std::vector<double> before = together;
            world.lowerObstacleClearances(batch, robot.section(i).radius, together.data());
            Points chain(batch.points());
            for (std::size_t l = 0; l < lanes; ++l)
            {
                for (std::size_t j = 0; j < chain.size(); ++j)
                    chain[j] = batch.point(j, l);
                alone.assign(chain.data(), chain.size(), batch.arcSegments(), batch.sagitta(l));
                std::vector<double> one(before.begin() + std::ptrdiff_t(l * o),
                                        before.begin() + std::ptrdiff_t((l + 1) * o));
                world.lowerObstacleClearances(alone, robot.section(i).radius, one.data());
                for (std::size_t k = 0; k < o; ++k)
                    ASSERT_EQ(together[l * o + k], one[k]) << "case " << n << ", lane " << l << ", obstacle " << k;
            }
        }
    }

    TEST(CollisionWorld, SectionBySectionClearancesEqualTheWholeBodys)
    {
        // lowerObstacleClearances over each section's capsules (as the potentials take them) gives
        // obstacleClearances: to the bit on the body sampled from the shape, and to rounding on the
        // body sampled with the bends the IK reads off the shape's end-points.
        const std::vector<Obstacle> obstacles = {pipe(), cylinder({30, 20, 60}, {0, 1, 0.3}, 6, 30),
                                                 box({-35, 10, 70}, {20, 15, 10}, 0.4), sphere({10, 40, 90}, 12),
                                                 capsule({-20, -40, 40}, {20, -50, 100}, 5)};
        const CollisionWorld world(sceneWith(obstacles));
        ASSERT_TRUE(world.measuresChains());
        const Robot robot = octArm();
        const BackboneSampler sampler(world.options().samplesPerSection);
        const std::size_t perSection = sampler.pointsPerSection();
        const unsigned m = sampler.samplesPerSection();
        const auto sectionBySection = [&](const Backbone &backbone, const Shape &shape)
        {
            std::vector<double> minima(obstacles.size(), inf);
            SampleBatch section;
            for (std::size_t i = 0; i < robot.size(); ++i)
            {
                section.assign(&backbone.points[i * perSection], perSection + 1, m, arcChordSagitta(shape[i], m));
                world.lowerObstacleClearances(section, robot.section(i).radius, minima.data());
            }
            return minima;
        };
        ompl::RNG rng(5);
        unsigned contacts = 0;
        const std::size_t count = test::trials(2000);
        for (unsigned i = 0; i < count; ++i)
        {
            const Shape shape = sampleShape(robot, rng);
            std::vector<double> whole(obstacles.size());
            world.obstacleClearances(shape.data(), whole.data());
            EXPECT_EQ(sectionBySection(sampler.sample(robot, shape), shape), whole) << "shape " << i;

            Shape solved(robot.size());
            std::vector<SectionBend> bends(robot.size());
            const Points xyz = forwardKinematics(robot, shape);
            ASSERT_EQ(inverseKinematics(robot, xyz.data(), solved.data(), nullptr, shape.data(), {}, bends.data()),
                      IkFailure::None);
            Backbone viaIk;
            sampler.sample(robot, solved.data(), viaIk, bends.data());
            const std::vector<double> minima = sectionBySection(viaIk, solved);
            // Arcs bent past a whole turn solve to the shorter arc: compare with the solution's body.
            world.obstacleClearances(solved.data(), whole.data());
            for (std::size_t j = 0; j < obstacles.size(); ++j)
                ASSERT_NEAR(minima[j], whole[j], 1e-9) << "shape " << i << " obstacle " << j;
            contacts += *std::min_element(minima.begin(), minima.end()) == 0.0;
        }
        EXPECT_GT(contacts, count / 20);
        EXPECT_LT(contacts, count - count / 20);
    }

    TEST(CollisionWorld, VoxelisedPrimitiveAgreesExceptWithinOneVoxel)
    {
        // Voxels whose centre lies in a sphere of radius R: their union V satisfies
        // S(R − δ) ⊂ V ⊂ S(R + δ), δ = half a voxel diagonal. So the map must collide wherever the
        // shrunk sphere does and be free wherever the grown one is. The map is in metres, posed.
        const double res = 0.04, scale = 100, delta = 0.5 * std::sqrt(3.0) * res * scale;
        const Eigen::Vector3d centerMap(0.1, -0.2, 0.3);
        const double radiusMap = 0.22;
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        pose.translation() = Eigen::Vector3d(5, 10, 40);
        const Eigen::Vector3d center = pose * (scale * centerMap);
        const double radius = scale * radiusMap;

        auto tree = std::make_shared<octomap::OcTree>(res);
        voxelise(*tree, centerMap.array() - radiusMap, centerMap.array() + radiusMap,
                 [&](const Eigen::Vector3d &c) { return (c - centerMap).norm() < radiusMap; });
        const Robot robot = octArm();
        const CollisionWorld voxels(sceneWith({octomapObstacle(tree, scale, pose)}));
        const CollisionWorld grown(sceneWith({sphere(center, radius + delta)}));
        const CollisionWorld shrunk(sceneWith({sphere(center, radius - delta)}));
        ompl::RNG rng(5);
        unsigned hits = 0, misses = 0;
        const std::size_t count = test::trials(4000);
        for (std::size_t i = 0; i < count; ++i)
        {
            const Shape shape = sampleShape(robot, rng);
            const bool hit = voxels.inCollision(shape.data());
            if (shrunk.inCollision(shape.data()))
                ASSERT_TRUE(hit) << "shape " << i;
            if (!grown.inCollision(shape.data()))
                ASSERT_FALSE(hit) << "shape " << i;
            hits += hit;
            misses += !hit;
        }
        EXPECT_GT(hits, count / 40);
        EXPECT_GT(misses, count / 40);
    }

    TEST(CollisionWorld, ConcurrentQueriesMatchSerialResults)
    {
        const Scene scene = sceneWith({pipe(), box({-35, 10, 70}, {20, 15, 10}, 0.4), cubeMesh({20, 30, 60}, 15),
                                       octomapObstacle(voxelCube(), 100)});
        const Robot robot = octArm();
        ompl::RNG rng(9);
        std::vector<Shape> shapes;
        for (std::size_t i = 0; i < test::trials(500); ++i)
            shapes.push_back(sampleShape(robot, rng));
        for (const BodyOptions &options : {BodyOptions{}, viaFcl})
        {
            const CollisionWorld world(scene, options);
            std::vector<int> serialHit;
            std::vector<double> serialClearance;
            for (const auto &shape : shapes)
            {
                serialHit.push_back(world.inCollision(shape.data()));
                serialClearance.push_back(world.clearance(shape.data()));
            }
            const unsigned threads = 4;
            std::vector<std::vector<int>> hit(threads, std::vector<int>(shapes.size()));
            std::vector<std::vector<double>> clearance(threads, std::vector<double>(shapes.size()));
            std::vector<std::thread> pool;
            for (unsigned t = 0; t < threads; ++t)
                pool.emplace_back(
                    [&, t]
                    {
                        // Each thread walks the shapes from a different offset, so that they overlap in time.
                        for (std::size_t j = 0; j < shapes.size(); ++j)
                        {
                            const std::size_t i = (j + t * shapes.size() / threads) % shapes.size();
                            hit[t][i] = world.inCollision(shapes[i].data());
                            clearance[t][i] = world.clearance(shapes[i].data());
                        }
                    });
            for (auto &thread : pool)
                thread.join();
            for (unsigned t = 0; t < threads; ++t)
            {
                EXPECT_EQ(hit[t], serialHit) << "thread " << t;
                EXPECT_EQ(clearance[t], serialClearance) << "thread " << t;
            }
        }
    }

    TEST(CollisionWorld, EmptyOctomapsMeetNothing)
    {
        auto empty = std::make_shared<octomap::OcTree>(0.1);
        auto onlyFree = std::make_shared<octomap::OcTree>(0.1);
        onlyFree->updateNode(octomap::point3d(0.0f, 0.0f, 0.5f), false);
        for (const auto &tree : {empty, onlyFree})
            for (const BodyOptions &options : {BodyOptions{}, viaFcl})
            {
                const CollisionWorld world(sceneWith({octomapObstacle(tree, 100)}), options);
                EXPECT_FALSE(world.inCollision(straight.data()));
                EXPECT_EQ(world.clearance(straight.data()), inf);
                double single = 0.0;
                world.obstacleClearances(straight.data(), &single);
                EXPECT_EQ(single, inf);
            }
    }

    TEST(CollisionWorld, NoObstaclesMeansInfiniteClearance)
    {
        const CollisionWorld world(sceneWith({}));
        EXPECT_EQ(world.obstacleCount(), 0u);
        EXPECT_FALSE(world.inCollision(straight.data()));
        EXPECT_EQ(world.clearance(straight.data()), inf);
    }

    TEST(CollisionWorld, SelfCollisionOfNonAdjacentSections)
    {
        // A U: base straight up to z = 36, middle bent by π over s (ends 2s/π away, pointing down),
        // tip straight down alongside the base: sections 1 and 3 are 2s/π apart, less both radii.
        const auto uShape = [](double s) { return Shape{{30, 0, 0}, {s, pi / s, 0}, {35, 0, 0}}; };
        const Shape open = uShape(30), closed = uShape(10);
        CollisionWorld off(sceneWith({})), on(sceneWith({}), BodyOptions{16, true, true});
        EXPECT_NEAR(on.selfClearance(open.data()), 2 * 30 / pi - 9, 1e-9);
        EXPECT_NEAR(on.clearance(open.data()), 2 * 30 / pi - 9, 1e-9);
        EXPECT_FALSE(on.inCollision(open.data()));
        EXPECT_EQ(on.selfClearance(closed.data()), 0.0);
        EXPECT_TRUE(on.inCollision(closed.data()));
        EXPECT_EQ(on.clearance(closed.data()), 0.0);
        EXPECT_FALSE(off.inCollision(closed.data()));
        EXPECT_EQ(off.clearance(closed.data()), inf);
        // Straight: the tip's first segment starts at the middle's dead end (z = 72), 36 above the
        // base's top; adjacent sections are never compared.
        EXPECT_NEAR(on.selfClearance(straight.data()), 72 - 36 - 9, 1e-9);
    }

    TEST(CollisionWorld, MoreSamplesPerSectionApproachTheArc)
    {
        // A bent base section (φ = 0: an arc about (1/κ, 0, 0) in the xz plane). A sphere outside the
        // bend sees the chords farther away than the arc, but their capsules are grown by the
        // sagitta (docs/kinematics.md §3): never above the arc's own clearance
        // |c − centre| − 1/κ − radii, and refining m brings them up to it, within twice the sagitta.
        const double kappa = 0.06;
        const Shape bent{{40, kappa, 0}, {30, 0, 0}, {35, 0, 0}};
        const Obstacle outside = sphere({18, 0, 30}, 4);
        const double arcClearance = (outside.center - Eigen::Vector3d(1 / kappa, 0, 0)).norm() - 1 / kappa - 4 - 4.5;
        double previous = -inf;
        for (unsigned m : {2u, 4u, 16u, 64u})
        {
            const CollisionWorld world(sceneWith({outside}), BodyOptions{m, false, true});
            const double clearance = world.clearance(bent.data());
            EXPECT_GE(clearance, previous) << "m = " << m;
            EXPECT_LE(clearance, arcClearance + 1e-12) << "m = " << m;
            previous = clearance;
        }
        const double sagitta = (1 - std::cos(40 * kappa / (2 * 64))) / kappa;
        EXPECT_NEAR(previous, arcClearance, 2 * sagitta);
    }

    TEST(CollisionWorld, RejectsMalformedObstaclesByName)
    {
        Obstacle bad = sphere({0, 0, 50}, -1);
        bad.name = "obstacles[3]";
        Obstacle noMesh = cubeMesh({0, 0, 0}, 1);
        noMesh.mesh.reset();
        Obstacle badIndex = cubeMesh({0, 0, 0}, 1);
        auto broken = std::make_shared<TriangleMesh>(*badIndex.mesh);
        broken->triangles[0][2] = 99;
        badIndex.mesh = broken;
        Obstacle noTree = octomapObstacle(nullptr);
        Obstacle zeroAxis = pipe();
        zeroAxis.axis = Eigen::Vector3d::Zero();
        Obstacle nanBox = box({0, 0, std::nan("")}, {1, 1, 1}, 0);
        for (const auto &o : {bad, noMesh, badIndex, noTree, zeroAxis, nanBox})
        {
            try
            {
                const CollisionWorld world(sceneWith({o}));
                ADD_FAILURE() << describeObstacle(o) << " accepted";
            }
            catch (const InputError &e)
            {
                EXPECT_NE(std::string(e.what()).find(describeObstacle(o)), std::string::npos) << e.what();
            }
        }
        const CollisionWorld world(sceneWith({pipe()}));
        const Shape nan{{30, 0, 0}, {30, std::nan(""), 0}, {35, 0, 0}};
        EXPECT_THROW(world.inCollision(nan.data()), InputError);
        EXPECT_THROW((CollisionWorld(sceneWith({}), BodyOptions{0, false, true})), InputError);
    }

    TEST(CollisionWorld, SafetyMarginMakesContactOfEveryClearanceUpToIt)
    {
        for (const auto &known : knownCases())
            for (const BodyOptions &options : {BodyOptions{}, viaFcl})
            {
                if (known.clearance == 0.0)
                    continue;
                SCOPED_TRACE(std::string(known.what) + (options.analyticDistances ? " (analytic)" : " (FCL)"));
                // Margins 0.01 either side of the clearance: well beyond FCL's accuracy.
                for (const double margin : {known.clearance - 0.01, known.clearance + 0.01})
                {
                    Scene scene = sceneWith({known.obstacle});
                    scene.safetyMargin = margin;
                    const CollisionWorld world(scene, options);
                    EXPECT_EQ(world.safetyMargin(), margin);
                    EXPECT_EQ(world.inCollision(straight.data()), margin > known.clearance);
                    // The clearance stays the true distance.
                    EXPECT_NEAR(world.clearance(straight.data()), known.clearance,
                                options.analyticDistances ? 1e-9 : 1e-4);
                }
            }
    }

    TEST(CollisionWorld, SafetyMarginAgreesWithClearanceOnRandomShapes)
    {
        Scene scene = sceneWith({pipe(), box({-35, 10, 70}, {20, 15, 10}, 0.4), cubeMesh({20, 30, 60}, 15),
                                 octomapObstacle(voxelCube(), 100)});
        scene.safetyMargin = 3.0;
        const Robot robot = octArm();
        ompl::RNG rng(11);
        for (const BodyOptions &options : {BodyOptions{}, viaFcl})
        {
            const CollisionWorld world(scene, options);
            unsigned withinMargin = 0, beyond = 0;
            // 600 under the sanitizers too (about a second there): fewer would leave too few shapes
            // within the margin.
            for (std::size_t i = 0; i < 600; ++i)
            {
                const Shape shape = sampleShape(robot, rng);
                const double clearance = world.clearance(shape.data());
                ASSERT_EQ(world.inCollision(shape.data()), clearance <= 3.0) << "shape " << i << ", " << clearance;
                withinMargin += clearance > 0.0 && clearance <= 3.0;
                beyond += clearance > 3.0;
            }
            // Shapes that touch nothing but come within the margin must be there for this to mean anything.
            EXPECT_GT(withinMargin, 10u);
            EXPECT_GT(beyond, 10u);
        }
    }

    TEST(CollisionWorld, SafetyMarginAppliesToSelfCollision)
    {
        // The open U of SelfCollisionOfNonAdjacentSections: sections 1 and 3 are 2·30/π − 9 ≈ 10.1 apart.
        const Shape open{{30, 0, 0}, {30, pi / 30, 0}, {35, 0, 0}};
        const double gap = 2 * 30 / pi - 9;
        for (const double margin : {gap - 0.1, gap + 0.1})
        {
            Scene scene = sceneWith({});
            scene.safetyMargin = margin;
            const CollisionWorld on(scene, BodyOptions{16, true, true}), off(scene);
            EXPECT_EQ(on.inCollision(open.data()), margin > gap);
            EXPECT_FALSE(off.inCollision(open.data())); // nothing to meet at all
        }
    }

    TEST(CollisionWorld, TheSelfGapCountsByHalfItsExcessInCertificates)
    {
        // Both capsules of a self pair move, so their gap may change at twice the rate MotionBound
        // bounds for the body against fixed obstacles (docs/motion-model.md §4): marginExcess
        // reports half the pair's excess, which changes no faster than an obstacle's.
        // The open U of SelfCollisionOfNonAdjacentSections, on an arm whose actuators sit 0.5 cm off
        // the backbone so that the U is within its Jones limits.
        const Robot bendy("bendy", {{28, 42, 0.5, 6, 4.5}, {24, 36, 0.5, 6, 4.5}, {28, 42, 0.5, 6, 4.5}});
        const Shape open{{30, 0, 0}, {30, pi / 30, 0}, {35, 0, 0}};
        const double gap = 2 * 30 / pi - 9;
        Scene scene = sceneWith({}, bendy);
        scene.safetyMargin = 1.0;
        const CollisionWorld on(scene, BodyOptions{16, true, true}), off(scene);
        EXPECT_NEAR(on.marginExcess(open.data(), inf), 0.5 * (gap - 1.0), 1e-9);
        EXPECT_GE(on.marginExcess(open.data(), 1.0), 1.0); // enough asked: any value past it
        EXPECT_EQ(off.marginExcess(open.data(), inf), inf);
        // The obstacles' excess when it is the smaller: a sphere 2.5 cm off the base section's side.
        Scene near = sceneWith({sphere({8.0, 0.0, 15.0}, 1.0)}, bendy);
        near.safetyMargin = 1.0;
        const CollisionWorld both(near, BodyOptions{16, true, true});
        EXPECT_NEAR(both.marginExcess(open.data(), inf), both.clearance(open.data()) - 1.0, 1e-9);
        EXPECT_LT(both.clearance(open.data()) - 1.0, 0.5 * (gap - 1.0));
    }

    TEST(CollisionWorld, RejectsABadSafetyMargin)
    {
        for (const double margin : {-0.5, std::nan(""), inf})
        {
            Scene scene = sceneWith({pipe()});
            scene.safetyMargin = margin;
            try
            {
                const CollisionWorld world(scene);
                ADD_FAILURE() << "margin " << margin << " accepted";
            }
            catch (const InputError &e)
            {
                EXPECT_NE(std::string(e.what()).find("safety_margin"), std::string::npos) << e.what();
            }
        }
    }

    TEST(CollisionFclGeometry, OctreeBoxFromContentAndInfiniteCylinderCoversTheClipBox)
    {
        const Eigen::AlignedBox3d clip(Eigen::Vector3d(-300, -200, -100), Eigen::Vector3d(300, 200, 400));
        // fcl::OcTree alone would claim 2^16 voxels each way; the object's box is the occupied cube.
        const auto voxels = detail::fclObject(octomapObstacle(voxelCube(), 100), clip);
        EXPECT_TRUE(voxels->getAABB().min_.isApprox(Eigen::Vector3d(15, -5, 45), 1e-9));
        EXPECT_TRUE(voxels->getAABB().max_.isApprox(Eigen::Vector3d(25, 5, 55), 1e-9));
        // The pipe, clipped: a finite piece on the same axis spanning the clip box.
        const auto piece = detail::fclObject(pipe(), clip);
        const auto &cylinder = static_cast<const fcl::Cylinderd &>(*piece->collisionGeometry());
        const Eigen::Vector3d center = piece->getTranslation();
        EXPECT_EQ(cylinder.radius, 8.5);
        EXPECT_NEAR(center.y(), -30, 1e-9);
        EXPECT_NEAR(center.z(), 80, 1e-9);
        EXPECT_NEAR(std::abs(piece->getRotation().col(2).x()), 1.0, 1e-12);
        EXPECT_LE(center.x() - 0.5 * cylinder.lz, -300);
        EXPECT_GE(center.x() + 0.5 * cylinder.lz, 300);
        // An octree without occupied voxels has no FCL object (FCL would walk a null root).
        EXPECT_EQ(detail::fclObject(octomapObstacle(std::make_shared<octomap::OcTree>(0.1)), clip), nullptr);
    }

    TEST(CollisionWorld, BuildingMapAgreesWithFcl)
    {
        // The bundled real map (metres → cm). The arm stands 10 cm above the floor (its top face at
        // z = 0) of a room, walls about a metre away: the straight arm clears the floor by 10 − 4.5.
        const std::string path = std::string(CRPLAN_SOURCE_DIR) + "/environments/maps/geb079.bt";
        ASSERT_TRUE(std::filesystem::exists(path)) << path;
        auto tree = std::make_shared<octomap::OcTree>(path);
        ASSERT_GT(tree->size(), 0u);
        Robot robot = octArm();
        robot.setBasePose({{2460, -36, 10}, {0, 0, 0}});
        const Scene scene = sceneWith({octomapObstacle(tree, 100)}, robot);
        const CollisionWorld analytic(scene), reference(scene, viaFcl);
        EXPECT_NEAR(analytic.clearance(straight.data()), 5.5, 1e-9);
        EXPECT_NEAR(reference.clearance(straight.data()), 5.5, 1e-6);
        ompl::RNG rng(13);
        unsigned hits = 0;
        const std::size_t count = test::trials(200);
        for (unsigned i = 0; i < count; ++i)
        {
            const Shape shape = sampleShape(robot, rng);
            const bool hit = analytic.inCollision(shape.data());
            const double clearance = analytic.clearance(shape.data());
            EXPECT_EQ(hit, clearance == 0.0);
            if (clearance > 1e-4 || hit)
                ASSERT_EQ(reference.inCollision(shape.data()), hit) << "shape " << i;
            if (i % 10 == 0) // FCL's octree distance is slow
                ASSERT_NEAR(reference.clearance(shape.data()), clearance, 1e-4 * std::max(1.0, clearance));
            hits += hit;
        }
        EXPECT_GT(hits, 0u);
        EXPECT_LT(hits, count);
    }
} // namespace crplan
