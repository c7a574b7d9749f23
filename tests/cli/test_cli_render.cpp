// `crplan render` and `crplan plan --render`, run as subprocesses: a path file drawn at the given
// size, and bad path files and options exiting with 2 and writing nothing.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "PathFiles.hpp"
#include "PngImage.hpp"
#include "Scenes.hpp"

#include "crplan/core/Kinematics.hpp"
#include "crplan/render/SceneRenderer.hpp"
#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

using crplan::test::nothingAt;
using crplan::test::pathJson;
using crplan::test::PngImage;
using crplan::test::runCrplan;

namespace
{
    const std::string pipeScene = crplan::bundledFile("octarm6_pipe.yaml");

    const crplan::Scene &pipe()
    {
        return crplan::test::bundledScene("octarm6_pipe.yaml");
    }
} // namespace

TEST(CliRender, DrawsAScenePathFileAtTheGivenSize)
{
    crplan::test::TempDir dir;
    const auto &scene = pipe();
    const std::string path = dir.write("path.json", pathJson({scene.start.shape, scene.goal.shape}, &scene.robot));
    const std::string out = dir.file("r.png");
    const auto r = runCrplan({"render", pipeScene, "--path", path, "--view", "iso", "--frames", "3", "--size",
                              "500x400", "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const PngImage image(out);
    EXPECT_EQ(image.width(), 500);
    EXPECT_EQ(image.height(), 400);
    EXPECT_TRUE(crplan::test::temporaryFilesIn(std::filesystem::path(out).parent_path()).empty());
}

TEST(CliRender, BadPathFilesExitWithTwoAndWriteNothing)
{
    crplan::test::TempDir dir;
    const auto &scene = pipe();
    const std::string out = dir.file("r.png");
    crplan::Shape twoSections(scene.start.shape.begin(), scene.start.shape.begin() + 2);
    const crplan::Robot otherRobot("other", {{20, 30, 2, 1, 3}, {20, 30, 2, 1, 3}, {20, 30, 2, 1, 3}});
    const std::vector<std::pair<std::string, std::string>> badPaths{
        {"missing", dir.file("absent.json")},
        {"not JSON", dir.write("a.json", "{\"states\": [")},
        {"NaN literal", dir.write("b.json", "{\"states\": [{\"skp\": [[NaN, 0, 0], [30, 0, 0], [35, 0, 0]]}]}")},
        {"null value", dir.write("c.json", "{\"states\": [{\"skp\": [[null, 0, 0], [30, 0, 0], [35, 0, 0]]}]}")},
        {"no states", dir.write("d.json", "{\"states\": []}")},
        {"wrong section count", dir.write("e.json", pathJson({twoSections}))},
        {"negative kappa", dir.write("f.json", "{\"states\": [{\"skp\": [[30, -1, 0], [30, 0, 0], [35, 0, 0]]}]}")},
        {"xyz of another robot", dir.write("g.json", pathJson({scene.start.shape}, &otherRobot))}};
    for (const auto &[what, file] : badPaths)
    {
        const auto r = runCrplan({"render", pipeScene, "--path", file, "-o", out});
        EXPECT_EQ(r.exitCode, 2) << what << "\n" << r.describe();
        EXPECT_NE(r.err.find("--path"), std::string::npos) << what << "\n" << r.err;
    }
    EXPECT_TRUE(nothingAt(out));
}

TEST(CliRender, BadOptionsExitWithTwoAndWriteNothing)
{
    crplan::test::TempDir dir;
    const std::string out = dir.file("r.png");
    const std::vector<std::vector<std::string>> badOptions{
        {"--view", "side"},   {"--size", "0x100"}, {"--size", "100000x100"}, {"--size", "big"},
        {"--frames", "0"},    {"--frames", "x"},  {"-o", dir.file("r.gif")}, {"-o", dir.file("no/dir/r.png")}};
    for (const auto &extra : badOptions)
    {
        std::vector<std::string> args{"render", pipeScene};
        if (extra[0] != "-o")
            args.insert(args.end(), {"-o", out});
        args.insert(args.end(), extra.begin(), extra.end());
        const auto r = runCrplan(args);
        EXPECT_EQ(r.exitCode, 2) << extra[0] << " " << extra[1] << "\n" << r.describe();
        EXPECT_FALSE(r.err.empty());
    }
    EXPECT_TRUE(nothingAt(out));
    EXPECT_TRUE(nothingAt(dir.file("r.gif")));
    // An empty scene name: was "internal error: filesystem error", exit 1.
    const auto empty = runCrplan({"render", "", "-o", out});
    EXPECT_EQ(empty.exitCode, 2) << empty.describe();
    EXPECT_NE(empty.err.find("empty file name"), std::string::npos) << empty.describe();
    EXPECT_TRUE(nothingAt(out));
}

TEST(CliRender, PlanRendersItsPath)
{
    crplan::test::TempDir dir;
    const std::string out = dir.file("plan.png");
    const auto bad = runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--seed", "5", "--render", dir.file("plan.jpg")});
    EXPECT_EQ(bad.exitCode, 2) << bad.describe();
    EXPECT_TRUE(nothingAt(dir.file("plan.jpg")));
    const auto r = runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--seed", "5", "--render", out});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const PngImage image(out);
    EXPECT_EQ(image.width(), crplan::RenderOptions{}.width);
    EXPECT_EQ(image.height(), crplan::RenderOptions{}.height);
}
