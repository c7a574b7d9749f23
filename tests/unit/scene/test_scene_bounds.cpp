// Obstacle and scene bounding boxes (Scene.hpp): tight around the obstacles' own geometry, and a
// scene's holding the reach and its finite obstacles but not infinite ones.
#include "crplan/collision/PointObstacleDistance.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include "Obstacles.hpp"
#include "Robots.hpp"
#include "Scenes.hpp"

#include <gtest/gtest.h>

#include <ompl/util/RandomNumbers.h>

namespace crplan
{
    namespace
    {
        using test::octArm;
        using test::octomapObstacle;
        using test::pipe;
        using test::sceneWith;
        using test::sphere;
        using test::voxelCube;

        /// Points on the obstacle's surface found by bisection along random rays from an inside
        /// point: all lie in bounds(), and they come close to each of its six faces.
        void expectTightBounds(const Obstacle &obstacle, const Eigen::Vector3d &inside, double tolerance)
        {
            const Eigen::AlignedBox3d box = obstacle.bounds();
            const double far = 10.0 * box.diagonal().norm();
            Eigen::AlignedBox3d reached;
            ompl::RNG rng(11);
            for (int i = 0; i < 4000; ++i)
            {
                Eigen::Vector3d direction(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
                direction.normalize();
                double lo = 0.0, hi = far;
                for (int k = 0; k < 60; ++k)
                {
                    const double mid = 0.5 * (lo + hi);
                    (signedDistance(obstacle, inside + mid * direction) < 0.0 ? lo : hi) = mid;
                }
                const Eigen::Vector3d surface = inside + lo * direction;
                EXPECT_TRUE(box.exteriorDistance(surface) < 1e-9) << surface.transpose();
                reached.extend(surface);
            }
            EXPECT_TRUE(reached.min().isApprox(box.min(), tolerance)) << reached.min().transpose();
            EXPECT_TRUE(reached.max().isApprox(box.max(), tolerance)) << reached.max().transpose();
        }
    } // namespace

    TEST(SceneBounds, PrimitiveBoundsAreTight)
    {
        Obstacle cylinder;
        cylinder.type = Obstacle::Type::Cylinder;
        cylinder.center = {5, -3, 20};
        cylinder.axis = Eigen::Vector3d(1, 2, 2).normalized();
        cylinder.radius = 4;
        cylinder.length = 30;
        expectTightBounds(cylinder, cylinder.center, 0.02);

        Obstacle box;
        box.type = Obstacle::Type::Box;
        box.center = {-4, 8, 12};
        box.size = {10, 4, 6};
        box.pose = BasePose{box.center, {0.4, -0.2, 0.9}}.transform();
        expectTightBounds(box, box.center, 0.02);

        Obstacle capsule;
        capsule.type = Obstacle::Type::Capsule;
        capsule.a = {0, 0, 0};
        capsule.b = {10, -5, 3};
        capsule.radius = 2;
        expectTightBounds(capsule, 0.5 * (capsule.a + capsule.b), 0.02);
    }

    TEST(SceneBounds, InfiniteCylinderHasNoBoundsAndSceneBoundsCoverTheRest)
    {
        Obstacle pipe;
        pipe.type = Obstacle::Type::Cylinder;
        pipe.axis = {1, 0, 0};
        pipe.radius = 8.5;
        EXPECT_TRUE(pipe.isInfinite());
        EXPECT_TRUE(pipe.bounds().isEmpty());

        const Scene rubble = loadScene(bundledFile("octarm6_rubble.yaml"));
        const Eigen::AlignedBox3d bounds = rubble.bounds();
        for (const Obstacle &o : rubble.obstacles)
            EXPECT_TRUE(bounds.contains(o.bounds())) << o.name;
        const Eigen::Vector3d reach = Eigen::Vector3d::Constant(rubble.robot.reach());
        EXPECT_TRUE(bounds.contains(Eigen::AlignedBox3d(-reach, reach)));
    }

    TEST(SceneBounds, HoldsReachAndFiniteObstaclesButNotInfiniteOnes)
    {
        const Robot robot = octArm();
        const double reach = robot.reach();
        const Scene reachOnly = sceneWith({pipe()});
        EXPECT_TRUE(reachOnly.bounds().isApprox(
            Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-reach), Eigen::Vector3d::Constant(reach))));
        const Scene far = sceneWith({sphere({400, 0, 0}, 10), octomapObstacle(voxelCube(), 100)});
        EXPECT_DOUBLE_EQ(far.bounds().max().x(), 410.0);
        EXPECT_DOUBLE_EQ(far.bounds().min().x(), -reach);
        EXPECT_DOUBLE_EQ(far.bounds().max().z(), reach);
    }
} // namespace crplan
