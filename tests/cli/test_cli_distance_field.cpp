// `crplan distance-field`, run as a subprocess: it reports the library's field, writes it with -o,
// and bad input fails cleanly.
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/collision/DistanceField.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace crplan
{
    TEST(CliDistanceField, ReportsAndWritesTheLibrarysField)
    {
        const test::TempDir dir;
        const std::string scenePath = bundledFile("octarm6_rubble.yaml");
        const std::string out = dir.file("rock.field");
        const test::CliResult run =
            test::runCrplan({"distance-field", scenePath, "--resolution", "2", "--no-cache", "-o", out, "--json"});
        ASSERT_EQ(run.exitCode, 0) << run.describe();
        const auto summary = nlohmann::json::parse(run.out);
        ASSERT_EQ(summary["fields"].size(), 1u); // the rock; the primitives have none
        const auto &field = summary["fields"][0];
        EXPECT_EQ(field["obstacle"], "rock");
        EXPECT_EQ(field["resolution"].get<double>(), 2.0);
        EXPECT_FALSE(field["from_cache"].get<bool>());
        EXPECT_EQ(field["cache_file"], "");

        const Scene scene = loadScene(scenePath);
        DistanceFieldOptions options;
        options.resolution = 2.0;
        options.cacheDirectory.clear();
        const DistanceField library = buildDistanceField(scene.obstacles.at(5), scene.robot, options).field;
        const DistanceField written = DistanceField::load(out);
        EXPECT_EQ(field["cell_count"].get<std::size_t>(), library.cellCount());
        EXPECT_EQ(field["bytes"].get<std::size_t>(), library.bytes());
        ASSERT_EQ(written.cells(), library.cells());
        EXPECT_EQ(written.distance(10.0, -40.0, 30.0), library.distance(10.0, -40.0, 30.0));
    }

    TEST(CliDistanceField, BadInputExitsWith2)
    {
        const std::string scenePath = bundledFile("octarm6_rubble.yaml");
        EXPECT_NE(test::runCrplan({"distance-field", scenePath, "--resolution", "-1"}).exitCode, 0);
        const test::CliResult missing = test::runCrplan({"distance-field", "no-such-scene.yaml"});
        EXPECT_EQ(missing.exitCode, 2) << missing.describe();
        EXPECT_TRUE(missing.out.empty());
    }
} // namespace crplan
