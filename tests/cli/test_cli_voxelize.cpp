// `crplan voxelize`, run as a subprocess: the map it writes is the library's, and bad input fails cleanly.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "Obstacles.hpp"

#include "crplan/collision/Voxelizer.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/scene/OctomapLoader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <octomap/OcTree.h>

namespace crplan
{
    namespace
    {
        using test::occupiedLeaves;
    } // namespace

    TEST(CliVoxelize, CliWritesTheSameMapAsTheLibrary)
    {
        const test::TempDir dir;
        const std::string out = (dir.path() / "rubble.bt").string();
        const std::string scenePath = bundledFile("octarm6_rubble.yaml");
        const test::CliResult run = test::runCrplan({"voxelize", scenePath, "--resolution", "2", "-o", out, "--json"});
        ASSERT_EQ(run.exitCode, 0) << run.describe();
        const auto summary = nlohmann::json::parse(run.out);
        const auto written = loadOctomap(out);
        EXPECT_EQ(summary["occupied_leaves"].get<std::size_t>(), occupiedLeafCount(*written));
        EXPECT_EQ(summary["resolution"].get<double>(), 2.0);

        const Scene scene = loadScene(scenePath);
        EXPECT_TRUE(occupiedLeaves(*written) == occupiedLeaves(*voxelize(scene.obstacles, scene.bounds(), 2.0)));

        const test::CliResult badOutput =
            test::runCrplan({"voxelize", scenePath, "--resolution", "2", "-o", dir.file("map.txt")});
        EXPECT_EQ(badOutput.exitCode, 2) << badOutput.describe();
        EXPECT_NE(badOutput.err.find("map.txt"), std::string::npos);
        EXPECT_TRUE(badOutput.out.empty());
        EXPECT_NE(test::runCrplan({"voxelize", scenePath, "--resolution", "-1", "-o", out}).exitCode, 0);
    }

    TEST(CliVoxelize, AResolutionWithTooManyVoxelsIsRefusedUpFront)
    {
        const test::TempDir dir;
        const test::CliResult run = test::runCrplan(
            {"voxelize", bundledFile("octarm6_pipe.yaml"), "--resolution", "0.1", "-o", dir.file("pipe.bt")});
        EXPECT_EQ(run.exitCode, 2) << run.describe();
        EXPECT_NE(run.err.find("more than the bound of 1000000000"), std::string::npos) << run.err;
        EXPECT_NE(run.err.find("coarser resolution"), std::string::npos) << run.err;
        EXPECT_TRUE(test::allEntries(dir.path()).empty());
    }
} // namespace crplan
