// Scene pictures (SceneRenderer.hpp, `crplan render`, `crplan plan --render`): sizes and formats,
// the arm where forward kinematics puts it in its sections' colours, obstacles where they are,
// every view of every bundled scene, frame choice, bad input with nothing written.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "PngImage.hpp"
#include "Scenes.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/render/SceneRenderer.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>

using crplan::test::near;
using crplan::test::nothingAt;
using crplan::test::PngImage;
using crplan::test::runCrplan;

namespace
{
    const std::string pipeScene = crplan::bundledFile("octarm6_pipe.yaml");

    const crplan::Scene &pipe()
    {
        return crplan::test::bundledScene("octarm6_pipe.yaml");
    }

    crplan::RenderOptions options(crplan::View view, int width = 600, int height = 450)
    {
        crplan::RenderOptions o;
        o.view = view;
        o.width = width;
        o.height = height;
        return o;
    }

    /// World point halfway along each section's arc.
    crplan::Points midArcPoints(const crplan::Robot &robot, const crplan::Shape &shape)
    {
        const auto frames = crplan::sectionFrames(robot, shape);
        crplan::Points out;
        for (std::size_t j = 0; j < shape.size(); ++j)
            out.push_back(frames[j].base.apply(crplan::sectionPoint(shape[j], 0.5)));
        return out;
    }

    bool isColour(const crplan::test::Rgb &pixel, const crplan::drawing::Colour &c, int tolerance = 3)
    {
        return near(pixel, c.r, c.g, c.b, tolerance);
    }

    /// A picture drawn as PNG and read back, with the projection it was drawn with.
    struct Rendered
    {
        crplan::SceneProjection projection;
        std::unique_ptr<PngImage> image;

        crplan::test::Rgb at(const Eigen::Vector3d &world) const
        {
            const Eigen::Vector2d p = projection.toPixel(world);
            return image->at(p.x(), p.y());
        }
    };

    Rendered render(const crplan::Scene &scene, const std::vector<crplan::Shape> &path, const crplan::RenderOptions &o)
    {
        const crplan::test::TempDir dir;
        const std::string png = dir.file("picture.png");
        crplan::renderScene(scene, path, o, png);
        return {crplan::sceneProjection(scene, path, o), std::make_unique<PngImage>(png)};
    }

    /// A path file as `crplan plan --out` writes it (skp rows only, or with xyz).
    std::string pathJson(const std::vector<crplan::Shape> &states, const crplan::Robot *withXyzOf = nullptr)
    {
        nlohmann::json list = nlohmann::json::array();
        for (const auto &shape : states)
        {
            nlohmann::json skp = nlohmann::json::array();
            for (const auto &s : shape)
                skp.push_back({s.s, s.kappa, s.phi});
            nlohmann::json state = {{"skp", skp}};
            if (withXyzOf)
            {
                nlohmann::json xyz = nlohmann::json::array();
                for (const auto &p : crplan::forwardKinematics(*withXyzOf, shape))
                    xyz.push_back({p.x(), p.y(), p.z()});
                state["xyz"] = xyz;
            }
            list.push_back(state);
        }
        return nlohmann::json{{"states", list}}.dump();
    }
} // namespace

TEST(Render, PicturesHaveTheStatedSizeInEachFormat)
{
    crplan::test::TempDir dir;
    const auto o = options(crplan::View::YZ, 321, 207);
    crplan::renderScene(pipe(), {}, o, dir.file("a.png"));
    const PngImage image(dir.file("a.png"));
    EXPECT_EQ(image.width(), 321);
    EXPECT_EQ(image.height(), 207);
    crplan::renderScene(pipe(), {}, o, dir.file("a.svg"));
    crplan::renderScene(pipe(), {}, o, dir.file("a.pdf"));
    EXPECT_EQ(crplan::test::fileStart(dir.file("a.pdf"), 5), "%PDF-");
    const std::string svgText = crplan::test::fileStart(dir.file("a.svg"));
    EXPECT_NE(svgText.find("<svg"), std::string::npos);
    EXPECT_NE(svgText.find("width=\"321pt\""), std::string::npos);
}

TEST(Render, StartSectionsAreDrawnInTheirColoursWhereForwardKinematicsPutsThem)
{
    for (const auto view : {crplan::View::YZ, crplan::View::XZ})
    {
        const auto picture = render(pipe(), {}, options(view));
        const auto mids = midArcPoints(pipe().robot, pipe().start.shape);
        for (std::size_t j = 0; j < mids.size(); ++j)
            EXPECT_TRUE(isColour(picture.at(mids[j]), crplan::sectionColour(j)))
                << crplan::toString(view) << " section " << j + 1;
    }
}

TEST(Render, PathEndIsDrawnSolidInSectionColours)
{
    const auto &scene = pipe();
    const std::vector<crplan::Shape> path{scene.start.shape, scene.waypoints[0].shape, scene.goal.shape};
    const auto picture = render(scene, path, options(crplan::View::YZ));
    const auto mids = midArcPoints(scene.robot, path.back());
    for (std::size_t j = 0; j < mids.size(); ++j)
        EXPECT_TRUE(isColour(picture.at(mids[j]), crplan::sectionColour(j))) << "section " << j + 1;
}

TEST(Render, ObstaclesWhereTheyAreAndBackgroundElsewhere)
{
    const auto &pipeAxis = pipe().obstacles[0].center; // (0, -30, 80), along x
    for (const auto view : {crplan::View::YZ, crplan::View::XZ})
    {
        const auto picture = render(pipe(), {}, options(view));
        // On the pipe's axis, away from the arm (x = -100 is still inside the scene bounds).
        EXPECT_TRUE(isColour(picture.at(pipeAxis + Eigen::Vector3d(-100, 0, 0)), crplan::obstacleColour))
            << crplan::toString(view);
        EXPECT_TRUE(isColour(picture.at(Eigen::Vector3d(100, 100, -100)), crplan::backgroundColour))
            << crplan::toString(view);
    }
}

TEST(Render, OctomapVoxelsAreShadedWhereThePipeIs)
{
    const auto scene = crplan::loadScene(crplan::bundledFile("octarm6_pipe_octomap.yaml"));
    const auto picture = render(scene, {}, options(crplan::View::YZ));
    const auto pixel = picture.at(Eigen::Vector3d(0, -30, 80));
    // Grey (the obstacle colour blended over white by voxel count), clearly not background.
    EXPECT_LE(std::abs(pixel.r - pixel.g) + std::abs(pixel.g - pixel.b), 2);
    EXPECT_LT(pixel.r, 230);
    EXPECT_GE(pixel.r, int(255 * crplan::obstacleColour.r) - 2);
    EXPECT_TRUE(isColour(picture.at(Eigen::Vector3d(0, 100, -100)), crplan::backgroundColour));
}

TEST(Render, EveryViewOfEveryBundledScene)
{
    crplan::test::TempDir dir;
    std::size_t scenes = 0;
    for (const auto &entry : std::filesystem::directory_iterator(crplan::environmentsDir()))
    {
        if (entry.path().extension() != ".yaml")
            continue;
        ++scenes;
        const auto scene = crplan::loadScene(entry.path().string());
        const std::vector<crplan::Shape> path{scene.start.shape, scene.goal.shape};
        for (const auto view : {crplan::View::YZ, crplan::View::XZ, crplan::View::XY, crplan::View::Iso})
        {
            const std::string png = dir.file(entry.path().stem().string() + crplan::toString(view) + ".png");
            crplan::renderScene(scene, path, options(view, 400, 300), png);
            const PngImage image(png);
            EXPECT_EQ(image.width(), 400) << png;
            EXPECT_EQ(image.height(), 300) << png;
        }
    }
    EXPECT_GE(scenes, 5u);
}

TEST(Render, FramesAreEquidistantByIndexWithBothEnds)
{
    using V = std::vector<std::size_t>;
    EXPECT_EQ(crplan::frameIndices(10, 4), (V{0, 3, 6, 9}));
    EXPECT_EQ(crplan::frameIndices(9, 3), (V{0, 4, 8}));
    EXPECT_EQ(crplan::frameIndices(3, 8), (V{0, 1, 2}));
    EXPECT_EQ(crplan::frameIndices(5, 1), (V{4}));
    EXPECT_TRUE(crplan::frameIndices(0, 3).empty());
    EXPECT_TRUE(crplan::frameIndices(7, 0).empty());
    for (std::size_t n = 1; n < 40; ++n)
        for (std::size_t k = 2; k < 12; ++k)
        {
            const auto f = crplan::frameIndices(n, k);
            ASSERT_EQ(f.size(), std::min(n, k));
            EXPECT_EQ(f.front(), 0u);
            EXPECT_EQ(f.back(), n - 1);
            for (std::size_t i = 1; i < f.size(); ++i)
                EXPECT_LT(f[i - 1], f[i]);
        }
}

TEST(Render, BadPathsAndOutputsThrowAndWriteNothing)
{
    crplan::test::TempDir dir;
    const auto o = options(crplan::View::YZ);
    const std::string png = dir.file("bad.png");
    crplan::Shape twoSections(pipe().start.shape.begin(), pipe().start.shape.begin() + 2);
    EXPECT_THROW(crplan::renderScene(pipe(), {twoSections}, o, png), crplan::InputError);
    crplan::Shape notFinite = pipe().start.shape;
    notFinite[1].kappa = NAN;
    EXPECT_THROW(crplan::renderScene(pipe(), {notFinite}, o, png), crplan::InputError);
    EXPECT_THROW(crplan::renderScene(pipe(), {}, options(crplan::View::YZ, 0, 100), png), crplan::InputError);
    EXPECT_THROW(crplan::renderScene(pipe(), {}, o, dir.file("bad.bmp")), crplan::InputError);
    EXPECT_THROW(crplan::renderScene(pipe(), {}, o, dir.file("no/such/dir.png")), crplan::InputError);
    EXPECT_TRUE(nothingAt(png));
    EXPECT_TRUE(nothingAt(dir.file("bad.bmp")));
    EXPECT_THROW(crplan::parseView("zy"), crplan::InputError);
}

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
    EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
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
