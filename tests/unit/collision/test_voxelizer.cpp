// Voxelising obstacles into octrees (Voxelizer.hpp); `crplan voxelize` is tested in tests/cli/test_cli_voxelize.cpp.
#include "crplan/collision/PointObstacleDistance.hpp"
#include "crplan/scene/OctomapLoader.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/collision/Voxelizer.hpp"

#include "Obstacles.hpp"
#include "Randomized.hpp"

#include <gtest/gtest.h>

#include <octomap/OcTree.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <vector>

namespace crplan
{
    namespace
    {
        bool occupiedAt(const octomap::OcTree &tree, const Eigen::Vector3d &p)
        {
            const octomap::OcTreeNode *node = tree.search(p.x(), p.y(), p.z());
            return node && tree.isNodeOccupied(node);
        }

        using test::occupiedLeaves;
    } // namespace

    TEST(Voxelizer, PipeVoxelsHugTheCylinder)
    {
        const Scene scene = loadScene(bundledFile("octarm6_pipe.yaml"));
        const Obstacle &pipe = scene.obstacles.at(0);
        const double resolution = test::sanitized() ? 2.0 : 1.0;
        const double halfDiagonal = 0.5 * std::sqrt(3.0) * resolution;
        const auto tree = voxelize(scene.obstacles, scene.bounds(), resolution);

        // Every occupied voxel's centre is inside the pipe or within half a diagonal of it.
        octomap::OcTree expanded(*tree);
        expanded.expand();
        double occupiedVolume = 0.0;
        for (auto it = expanded.begin_leafs(); it != expanded.end_leafs(); ++it)
        {
            if (!expanded.isNodeOccupied(*it))
                continue;
            occupiedVolume += std::pow(resolution, 3);
            const Eigen::Vector3d centre(it.getX(), it.getY(), it.getZ());
            EXPECT_LE(signedDistance(pipe, centre), halfDiagonal + 1e-9) << centre.transpose();
            EXPECT_TRUE(scene.bounds().contains(centre)); // the infinite pipe clipped to the bounds
        }
        // Between the clipped pipe's volume and that of the pipe inflated by a voxel diagonal.
        const double length = scene.bounds().sizes().x();
        EXPECT_GT(occupiedVolume, M_PI * std::pow(pipe.radius, 2) * length);
        EXPECT_LT(occupiedVolume, M_PI * std::pow(pipe.radius + 2.0 * halfDiagonal, 2) * (length + resolution));

        EXPECT_TRUE(occupiedAt(*tree, {0.25, -30.25, 80.25}));                                 // on the axis
        EXPECT_FALSE(occupiedAt(*tree, {0.25, -30.25, 80.0 + 8.5 + 2.0 * resolution + 0.25})); // 2 voxels out
        // Both clipped ends reach the bounds.
        EXPECT_TRUE(occupiedAt(*tree, {scene.bounds().min().x() + 0.25, -30.25, 80.25}));
        EXPECT_TRUE(occupiedAt(*tree, {scene.bounds().max().x() - 0.25, -30.25, 80.25}));

        // Any point of the pipe lies in an occupied voxel (its voxel's centre is within half a
        // diagonal of it); a point more than a diagonal outside lies in an unoccupied one.
        ompl::RNG rng(3);
        for (int i = 0; i < 2000; ++i)
        {
            const Eigen::Vector3d p(rng.uniformReal(-150, 150), rng.uniformReal(-45, -15), rng.uniformReal(65, 95));
            const double d = signedDistance(pipe, p);
            if (d <= 0.0)
                EXPECT_TRUE(occupiedAt(*tree, p)) << p.transpose();
            else if (d > 2.0 * halfDiagonal)
                EXPECT_FALSE(occupiedAt(*tree, p)) << p.transpose();
        }
    }

    TEST(Voxelizer, BundledPipeMapIsUpToDate)
    {
        const Scene scene = loadScene(bundledFile("octarm6_pipe.yaml"));
        const auto shipped = loadOctomap(bundledFile("maps/octarm6_pipe.bt"));
        const double resolution = shipped->getResolution();
        ASSERT_EQ(resolution, 0.5);
        // A 10 cm slice across the pipe, voxel by voxel.
        const Eigen::AlignedBox3d slice(Eigen::Vector3d(-5, -45, 65), Eigen::Vector3d(5, -15, 95));
        const auto fresh = voxelize(scene.obstacles, slice, resolution);
        for (double x = -4.75; x < 5; x += resolution)
            for (double y = -44.75; y < -15; y += resolution)
                for (double z = 65.25; z < 95; z += resolution)
                    ASSERT_EQ(occupiedAt(*fresh, {x, y, z}), occupiedAt(*shipped, {x, y, z}))
                        << x << " " << y << " " << z;
        if (test::sanitized())
            return; // the whole map takes a minute under the sanitizers
        EXPECT_TRUE(occupiedLeaves(*voxelize(scene.obstacles, scene.bounds(), resolution)) == occupiedLeaves(*shipped));
    }

    TEST(Voxelizer, MeshAndPrimitivesAgreeOnACube)
    {
        // The unit cube mesh scaled to 10 and a 10 cm box at the same pose give the same voxels.
        const Eigen::Isometry3d pose = BasePose{{3, -2, 40}, {0.3, 0.1, 0.7}}.transform();
        Obstacle mesh;
        mesh.type = Obstacle::Type::Mesh;
        mesh.mesh = std::make_shared<TriangleMesh>(test::unitCube());
        mesh.solid = true;
        mesh.pose = pose;
        mesh.scale = 10.0;
        Obstacle box;
        box.type = Obstacle::Type::Box;
        box.center = pose.translation();
        box.size = Eigen::Vector3d::Constant(10.0);
        box.pose = pose;
        const Eigen::AlignedBox3d region(Eigen::Vector3d(-20, -20, 20), Eigen::Vector3d(20, 20, 60));
        EXPECT_TRUE(occupiedLeaves(*voxelize({mesh}, region, 1.0)) == occupiedLeaves(*voxelize({box}, region, 1.0)));
    }

    TEST(Voxelizer, RejectsWhatItCannotVoxelise)
    {
        const Scene scene = loadScene(bundledFile("octarm6_pipe_octomap.yaml"));
        EXPECT_THROW(voxelize(scene.obstacles, scene.bounds(), 1.0), InputError);
        const Scene pipe = loadScene(bundledFile("octarm6_pipe.yaml"));
        EXPECT_THROW(voxelize(pipe.obstacles, pipe.bounds(), 0.0), InputError);
        EXPECT_THROW(voxelize(pipe.obstacles, pipe.bounds(), std::nan("")), InputError);
        // 1 mm voxels over ±155 cm exceed the 65 536-voxel key range per axis.
        EXPECT_THROW(voxelize(pipe.obstacles, pipe.bounds(), 0.001), InputError);
    }

    TEST(Voxelizer, VoxelsToTestAndVoxelsOccupiedAreBounded)
    {
        // The pipe scene's infinite cylinders cross the ±155 cm region: at 0.1 cm that is about
        // 3e10 voxels to test (the marking took minutes and gigabytes); at 1 cm about 3e7.
        const Scene pipe = loadScene(bundledFile("octarm6_pipe.yaml"));
        const auto refusal = [](const std::vector<Obstacle> &obstacles, const Eigen::AlignedBox3d &region, double h,
                                std::size_t maxOccupied = bounds::voxelizedOccupied)
        {
            try
            {
                voxelize(obstacles, region, h, maxOccupied);
            }
            catch (const InputError &e)
            {
                return std::string(e.what());
            }
            return std::string("accepted");
        };
        EXPECT_NE(refusal(pipe.obstacles, pipe.bounds(), 0.1).find("more than the bound of 1000000000"),
                  std::string::npos);
        EXPECT_GT(occupiedLeaves(*voxelize(pipe.obstacles, pipe.bounds(), 2.0)).size(), 0u);
        // A solid box fills its inside: 41³ = 68,921 voxels occupied at 1 cm, over a bound of 50,000.
        Obstacle box;
        box.type = Obstacle::Type::Box;
        box.size = Eigen::Vector3d(40.0, 40.0, 40.0);
        const Eigen::AlignedBox3d region(Eigen::Vector3d::Constant(-20.0), Eigen::Vector3d::Constant(20.0));
        EXPECT_NE(refusal({box}, region, 1.0, 50'000).find("more than 50000 occupied voxels"), std::string::npos);
        EXPECT_EQ(refusal({box}, region, 1.0, 70'000), "accepted");
    }
} // namespace crplan
