// Point–obstacle signed distances (PointObstacleDistance.hpp) against closed forms and brute force.
#include "crplan/collision/PointObstacleDistance.hpp"

#include "Obstacles.hpp"

#include <gtest/gtest.h>

#include <octomap/OcTree.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

namespace crplan
{
    namespace
    {
        using test::box;
        using test::cubeMesh;
        using test::cylinder;
        using test::sphere;
    } // namespace

    TEST(PointObstacleDistance, SphereAndCapsuleClosedForms)
    {
        EXPECT_DOUBLE_EQ(signedDistance(sphere({1, 2, 3}, 2.0), {1, 2, 8}), 3.0);
        EXPECT_DOUBLE_EQ(signedDistance(sphere({1, 2, 3}, 2.0), {1, 2, 3}), -2.0);

        Obstacle capsule;
        capsule.type = Obstacle::Type::Capsule;
        capsule.a = {0, 0, 0};
        capsule.b = {10, 0, 0};
        capsule.radius = 1.0;
        EXPECT_DOUBLE_EQ(signedDistance(capsule, {5, 3, 0}), 2.0);  // beside the segment
        EXPECT_DOUBLE_EQ(signedDistance(capsule, {13, 4, 0}), 4.0); // past end b: 5 − 1
        capsule.b = capsule.a;                                      // degenerate: a sphere
        EXPECT_DOUBLE_EQ(signedDistance(capsule, {0, 0, 5}), 4.0);
    }

    TEST(PointObstacleDistance, CylinderFiniteAndInfinite)
    {
        const Obstacle pipe = cylinder({0, -30, 80}, {1, 0, 0}, 8.5, INFINITY);
        EXPECT_NEAR(signedDistance(pipe, {1e6, -30, 100}), 11.5, 1e-9); // x is irrelevant
        EXPECT_NEAR(signedDistance(pipe, {0, -30, 80}), -8.5, 1e-12);

        const Obstacle can = cylinder({0, 0, 0}, {0, 0, 2}, 2.0, 10.0);
        EXPECT_NEAR(signedDistance(can, {0, 0, 8}), 3.0, 1e-12);                  // above the cap
        EXPECT_NEAR(signedDistance(can, {5, 0, 0}), 3.0, 1e-12);                  // beside the side
        EXPECT_NEAR(signedDistance(can, {5, 0, 9}), std::hypot(3.0, 4.0), 1e-12); // off the rim
        EXPECT_NEAR(signedDistance(can, {0, 0, 4.5}), -0.5, 1e-12);               // inside, near a cap
    }

    TEST(PointObstacleDistance, RotatedBoxAgreesWithItsLocalFrame)
    {
        const Eigen::Vector3d rpy(0.3, -0.7, 1.1);
        const Obstacle b = box({5, -2, 7}, {4, 6, 2}, rpy);
        // A point 3 cm outside face +x of the box's own frame, mapped to the world.
        const Eigen::Vector3d world = b.pose * Eigen::Vector3d(2.0 + 3.0, 1.0, -0.5);
        EXPECT_NEAR(signedDistance(b, world), 3.0, 1e-12);
        EXPECT_NEAR(signedDistance(b, b.pose * Eigen::Vector3d(0, 0, 0.8)), -0.2, 1e-12);
        // Off a corner: distance to the corner point.
        const Eigen::Vector3d corner(2, 3, 1), off(1, 2, 2);
        EXPECT_NEAR(signedDistance(b, b.pose * (corner + off)), off.norm(), 1e-12);
    }

    TEST(PointObstacleDistance, ClosedMeshCubeMatchesTheBoxPrimitive)
    {
        // The same cube as a mesh (edge 2, scaled by 3, placed and rotated) and as a box (edge 6).
        const Eigen::Isometry3d pose = BasePose{{10, 0, -4}, {0.2, 0.4, -0.9}}.transform();
        const Obstacle mesh = cubeMesh(2.0, pose, 3.0);
        const Obstacle primitive = box({10, 0, -4}, {6, 6, 6}, {0.2, 0.4, -0.9});
        ompl::RNG rng(7);
        for (int i = 0; i < 500; ++i)
        {
            const Eigen::Vector3d p(rng.uniformReal(0, 20), rng.uniformReal(-10, 10), rng.uniformReal(-14, 6));
            EXPECT_NEAR(signedDistance(mesh, p), signedDistance(primitive, p), 1e-9) << p.transpose();
        }
    }

    TEST(PointObstacleDistance, OctomapClearanceCountsVoxelHalfDiagonal)
    {
        auto tree = std::make_shared<octomap::OcTree>(1.0);
        tree->updateNode(octomap::point3d(0.5f, 0.5f, 0.5f), true); // voxel centred at (0.5, 0.5, 0.5)
        Obstacle map;
        map.type = Obstacle::Type::Octomap;
        map.octree = tree;
        map.scale = 10.0; // map units are 10 world units: centre at (5, 5, 5), half-diagonal 5·√3
        const double halfDiagonal = 5.0 * std::sqrt(3.0);
        EXPECT_FALSE(isClear(map, {5, 5, 5 + 2.0 + halfDiagonal - 0.01}, 2.0));
        EXPECT_TRUE(isClear(map, {5, 5, 5 + 2.0 + halfDiagonal + 0.01}, 2.0));
        EXPECT_THROW(signedDistance(map, {0, 0, 0}), std::invalid_argument);
    }
} // namespace crplan
