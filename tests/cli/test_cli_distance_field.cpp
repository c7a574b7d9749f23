// `crplan distance-field`, run as a subprocess: it reports the library's field, writes it with -o,
// and bad input fails cleanly.
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/collision/DistanceField.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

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

    // Issue #26, row 15: a cache entry with one byte changed is reported, built anew and replaced,
    // never used; the replacement is then read silently.
    TEST(CliDistanceField, ACorruptCacheEntryIsReportedAndRebuilt)
    {
        const test::TempDir dir;
        const std::vector<std::string> command{"env", "CRPLAN_CACHE_DIR=" + dir.file("cache"), CRPLAN_CLI,
                                               "distance-field", bundledFile("octarm6_rubble.yaml"), "--resolution",
                                               "2", "--json"};
        const auto fieldOf = [](const test::CliResult &r) { return nlohmann::json::parse(r.out)["fields"][0]; };
        const test::CliResult built = test::runCommand(command);
        ASSERT_EQ(built.exitCode, 0) << built.describe();
        const std::string entry = fieldOf(built)["cache_file"];
        const std::string good = test::readFile(entry);
        std::string bad = good;
        bad[good.size() / 2] = char(bad[good.size() / 2] ^ 1);
        dir.write("cache/distance-fields/" + std::filesystem::path(entry).filename().string(), bad);

        const test::CliResult rebuilt = test::runCommand(command);
        ASSERT_EQ(rebuilt.exitCode, 0) << rebuilt.describe();
        EXPECT_FALSE(fieldOf(rebuilt)["from_cache"].get<bool>());
        EXPECT_NE(rebuilt.err.find("crplan: warning: distance field '" + entry + "': its checksum does not match"),
                  std::string::npos)
            << rebuilt.err;
        EXPECT_EQ(test::readFile(entry), good);
        const test::CliResult cached = test::runCommand(command);
        EXPECT_TRUE(fieldOf(cached)["from_cache"].get<bool>());
        EXPECT_EQ(cached.err.find("warning"), std::string::npos) << cached.err;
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
