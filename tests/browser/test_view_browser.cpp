// The viewer pages of `crplan view` opened in headless Chromium (WebGL through its software renderer):
// every bundled scene opens without a script error or console message, and the screenshots show each
// section's colour where forward kinematics puts it, the obstacle's colour, and the pose the time in
// the URL asks for.
#include "Browser.hpp"
#include "CliRunner.hpp"
#include "Files.hpp"
#include "PathFiles.hpp"
#include "PngImage.hpp"

#include "crplan/core/Kinematics.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/view/detail/ExposedFaces.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

using crplan::test::openInBrowser;
using crplan::test::PngImage;
using crplan::test::Rgb;
using crplan::test::runCrplan;

namespace
{
    constexpr int width = 1200, height = 800;

    /// What the page reports in #crplan-probe (src/view/viewer.js), parsed; null when it is absent
    /// (the script did not run to its end).
    nlohmann::json probeOf(const crplan::test::BrowserRun &run)
    {
        const std::string text = run.elementText("crplan-probe");
        return text.empty() ? nlohmann::json(nullptr) : nlohmann::json::parse(text);
    }

    /// Where the page's camera puts world point p, in screenshot pixels (three.js' matrix elements
    /// are column-major; y grows downwards on the screen).
    Eigen::Vector2d project(const nlohmann::json &probe, const Eigen::Vector3d &p)
    {
        Eigen::Matrix4d viewProjection;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                viewProjection(r, c) = probe["viewProjection"][std::size_t(4 * c + r)].get<double>();
        const Eigen::Vector4d clip = viewProjection * p.homogeneous();
        const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
        return {(ndc.x() + 1.0) / 2.0 * probe["width"].get<double>(),
                (1.0 - ndc.y()) / 2.0 * probe["height"].get<double>()};
    }

    /// `channel` (0 red, 1 green, 2 blue) exceeds both others by at least `margin` (of 255): the
    /// section colours (viewer.js) stay so under the page's lighting.
    bool dominated(const Rgb &pixel, int channel, int margin = 25)
    {
        const int value[3] = {pixel.r, pixel.g, pixel.b};
        for (int other = 0; other < 3; ++other)
            if (other != channel && value[channel] < value[other] + margin)
                return false;
        return true;
    }

    /// The obstacles' sand colour (0xc8b99a) under any of the page's light: red ≥ green > blue, all bright.
    bool sand(const Rgb &pixel)
    {
        return pixel.r >= pixel.g && pixel.g >= pixel.b + 10 && pixel.b >= 50 && pixel.r - pixel.b <= 90;
    }

    std::string describe(const Rgb &pixel)
    {
        return "(" + std::to_string(pixel.r) + ", " + std::to_string(pixel.g) + ", " + std::to_string(pixel.b) + ")";
    }

    /// Mid-arc points of every section, in the world.
    std::vector<Eigen::Vector3d> sectionMiddles(const crplan::Robot &robot, const crplan::Shape &shape)
    {
        std::vector<Eigen::Vector3d> points;
        const auto frames = crplan::sectionFrames(robot, shape);
        for (std::size_t i = 0; i < shape.size(); ++i)
            points.push_back(frames[i].base.apply(crplan::sectionPoint(shape[i], 0.5)));
        return points;
    }

    void expectNoPageErrors(const crplan::test::BrowserRun &run, const std::string &what)
    {
        EXPECT_EQ(run.result.exitCode, 0) << what << "\n" << run.result.describe();
        EXPECT_EQ(run.elementText("crplan-errors"), "") << what;
        EXPECT_FALSE(probeOf(run).is_null()) << what << ": the page's script did not finish\n"
                                             << run.dom.substr(0, 2000);
        for (const std::string &message : run.console())
            ADD_FAILURE() << what << ": console message " << message;
    }
} // namespace

namespace
{
    /// Every bundled scene file (environments/*.yaml), by name.
    std::vector<std::string> bundledScenes()
    {
        std::vector<std::string> names;
        for (const auto &entry : std::filesystem::directory_iterator(std::string(CRPLAN_SOURCE_DIR) + "/environments"))
            if (entry.path().extension() == ".yaml")
                names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    /// One test per scene, so that ctest runs them side by side and each has its own time limit.
    class ViewBrowserScene : public ::testing::TestWithParam<std::string>
    {
    };
} // namespace

TEST_P(ViewBrowserScene, OpensWithoutErrors)
{
    const crplan::test::TempDir dir;
    const std::string scenePath = crplan::bundledFile(GetParam());
    const std::string page = dir.file("view.html");
    const auto r = runCrplan({"view", scenePath, "-o", page});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const auto run = openInBrowser("file://" + page, 800, 600);
    expectNoPageErrors(run, GetParam());
    const crplan::Scene scene = crplan::loadScene(scenePath);
    const bool octomap =
        std::any_of(scene.obstacles.begin(), scene.obstacles.end(),
                    [](const crplan::Obstacle &o) { return o.type == crplan::Obstacle::Type::Octomap; });
    EXPECT_EQ(probeOf(run)["voxelFaces"].get<int>() > 0, octomap);
}

INSTANTIATE_TEST_SUITE_P(Bundled, ViewBrowserScene, ::testing::ValuesIn(bundledScenes()),
                         [](const ::testing::TestParamInfo<std::string> &info)
                         {
                             std::string name = std::filesystem::path(info.param).stem().string();
                             std::replace_if(
                                 name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
                             return name;
                         });

TEST(ViewBrowser, AScriptErrorShowsOnThePageAndInTheConsole)
{
    // What makes the empty error element and console of the tests above mean something.
    const crplan::test::TempDir dir;
    const std::string page = dir.file("view.html");
    ASSERT_EQ(runCrplan({"view", crplan::bundledFile("octarm6_pipe.yaml"), "-o", page}).exitCode, 0);
    std::string html = crplan::test::readFile(page);
    html.insert(html.rfind("</body>"), "<script>crplanNoSuchFunction();</script>\n");
    dir.write("broken.html", html);
    const auto run = openInBrowser("file://" + dir.file("broken.html"), 800, 600, "", 500);
    EXPECT_NE(run.elementText("crplan-errors").find("crplanNoSuchFunction"), std::string::npos)
        << run.dom.substr(0, 2000);
    const auto console = run.console();
    EXPECT_TRUE(std::any_of(console.begin(), console.end(),
                            [](const std::string &message)
                            { return message.find("crplanNoSuchFunction") != std::string::npos; }));
}

TEST(ViewBrowser, ShowsEachSectionWhereForwardKinematicsPutsItAtTheTimeAsked)
{
    const crplan::test::TempDir dir;
    const std::string scenePath =
        dir.write("scene.yaml", "robot: " + std::string(CRPLAN_SOURCE_DIR) +
                                    "/environments/robots/octarm6.yaml\n"
                                    "obstacles:\n"
                                    "  - {type: sphere, center: [60, -40, 40], radius: 15}\n"
                                    "start: {skp: [[30, 0, 0], [30, 0, 0], [35, 0, 0]]}\n"
                                    "goal: {skp: [[35, 0.02, 0], [35, 0.02, 0], [40, 0.02, 0]]}\n");
    const crplan::Scene scene = crplan::loadScene(scenePath);
    // Bent towards −x, then towards +y: away from the ball, and apart in the picture.
    const crplan::Shape first{{35, 0.03, M_PI}, {35, 0.03, M_PI}, {40, 0.03, M_PI}};
    const crplan::Shape last{{35, 0.03, M_PI / 2}, {35, 0.03, M_PI / 2}, {40, 0.03, M_PI / 2}};
    const std::string path = dir.write("path.json", crplan::test::pathJson({first, last}, &scene.robot));
    const std::string page = dir.file("view.html");
    const auto r = runCrplan({"view", scenePath, "--path", path, "-o", page});
    ASSERT_EQ(r.exitCode, 0) << r.describe();

    // A fixed drawing size: Chromium's DOM is taken in a smaller viewport than its screenshot.
    const std::string sizeOption = "size=" + std::to_string(width) + "x" + std::to_string(height);
    const std::string atStart = dir.file("t0.png"), atEnd = dir.file("t1.png");
    const auto run0 = openInBrowser("file://" + page + "#t=0&ghosts=0&" + sizeOption, width, height, atStart);
    const auto run1 = openInBrowser("file://" + page + "#t=1&ghosts=0&" + sizeOption, width, height, atEnd);
    expectNoPageErrors(run0, "t=0");
    expectNoPageErrors(run1, "t=1");
    const nlohmann::json probe = probeOf(run0);
    ASSERT_FALSE(probe.is_null());
    EXPECT_EQ(probe["viewProjection"], probeOf(run1)["viewProjection"]) << "the camera does not depend on the time";
    const PngImage image0(atStart), image1(atEnd);
    ASSERT_EQ(image0.width(), width);
    ASSERT_EQ(image0.height(), height);

    const auto middles0 = sectionMiddles(scene.robot, first), middles1 = sectionMiddles(scene.robot, last);
    for (std::size_t i = 0; i < 3; ++i)
    {
        const Eigen::Vector2d p0 = project(probe, middles0[i]), p1 = project(probe, middles1[i]);
        EXPECT_TRUE(dominated(image0.at(p0.x(), p0.y()), int(i)))
            << "section " << i << " at t=0, pixel " << p0.transpose() << ": " << describe(image0.at(p0.x(), p0.y()));
        EXPECT_TRUE(dominated(image1.at(p1.x(), p1.y()), int(i)))
            << "section " << i << " at t=1, pixel " << p1.transpose() << ": " << describe(image1.at(p1.x(), p1.y()));
    }
    // The tip section has left its place at t=0 by t=1, and the picture shows it.
    const Eigen::Vector2d tip0 = project(probe, middles0[2]);
    EXPECT_FALSE(dominated(image1.at(tip0.x(), tip0.y()), 2)) << describe(image1.at(tip0.x(), tip0.y()));

    const Eigen::Vector2d ball = project(probe, scene.obstacles[0].center);
    EXPECT_TRUE(sand(image0.at(ball.x(), ball.y())))
        << ball.transpose() << ": " << describe(image0.at(ball.x(), ball.y()));
    EXPECT_TRUE(sand(image1.at(ball.x(), ball.y())))
        << ball.transpose() << ": " << describe(image1.at(ball.x(), ball.y()));
}

// An octomap's voxels, drawn as the mesh of their exposed faces (docs/viewer.md "Octomap voxels"), show
// the obstacle colour where the block is, turned as the scene turns the map.
TEST(ViewBrowser, ShowsTheObstacleColourWhereTheVoxelsAre)
{
    const crplan::test::TempDir dir;
    octomap::OcTree tree(2.0);
    for (float x = -9; x < 10; x += 2)
        for (float y = -9; y < 10; y += 2)
            for (float z = -9; z < 10; z += 2)
                tree.updateNode(octomap::point3d(x, y, z), true);
    ASSERT_TRUE(tree.writeBinary(dir.file("block.bt")));
    const Eigen::Vector3d centre(60, -40, 40);
    const std::string scenePath =
        dir.write("scene.yaml", "robot: " + std::string(CRPLAN_SOURCE_DIR) +
                                    "/environments/robots/octarm6.yaml\n"
                                    "obstacles:\n"
                                    "  - {type: octomap, file: block.bt, position: [60, -40, 40], rpy: [0, 0, 0.4]}\n"
                                    "start: {skp: [[30, 0, 0], [30, 0, 0], [35, 0, 0]]}\n"
                                    "goal: {skp: [[35, 0.02, 0], [35, 0.02, 0], [40, 0.02, 0]]}\n");
    const std::string page = dir.file("view.html");
    const auto r = runCrplan({"view", scenePath, "-o", page});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const std::string png = dir.file("view.png");
    const std::string sizeOption = "size=" + std::to_string(width) + "x" + std::to_string(height);
    const auto run = openInBrowser("file://" + page + "#ghosts=0&" + sizeOption, width, height, png);
    expectNoPageErrors(run, "voxel block");
    const nlohmann::json probe = probeOf(run);
    ASSERT_FALSE(probe.is_null());
    // The page builds a face for every exposed-face bit crplan wrote.
    EXPECT_EQ(probe["voxelFaces"].get<std::size_t>(),
              crplan::view::detail::faceCount(crplan::view::detail::exposedLeaves(tree)));
    const PngImage image(png);
    const Eigen::Vector2d at = project(probe, centre);
    EXPECT_TRUE(sand(image.at(at.x(), at.y()))) << at.transpose() << ": " << describe(image.at(at.x(), at.y()));
    // Above the block (30 cm higher, where nothing is), no obstacle colour.
    const Eigen::Vector2d beside = project(probe, centre + Eigen::Vector3d(0, 0, 30));
    EXPECT_FALSE(sand(image.at(beside.x(), beside.y())))
        << beside.transpose() << ": " << describe(image.at(beside.x(), beside.y()));
}
