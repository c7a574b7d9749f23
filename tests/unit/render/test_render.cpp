// Scene pictures (SceneRenderer.hpp): sizes and formats, the arm where forward kinematics puts it in
// its sections' colours, obstacles where they are, every view of every bundled scene, frame choice,
// bad input with nothing written. `crplan render` and `plan --render`: tests/cli/test_cli_render.cpp.
#include "Files.hpp"
#include "PngImage.hpp"
#include "Scenes.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/render/SceneRenderer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

using crplan::test::near;
using crplan::test::nothingAt;
using crplan::test::PngImage;

namespace
{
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

TEST(Render, AutoFramingFitsABuildingsMapToTheArmsReachAndKeepsSmallScenesWhole)
{
    // The cm the 600-pixel-wide picture spans per pixel under each framing, in the yz view.
    const auto cmPerPixel = [](const crplan::Scene &scene, crplan::Framing framing)
    {
        crplan::RenderOptions o = options(crplan::View::YZ);
        o.framing = framing;
        return 1.0 / crplan::sceneProjection(scene, {}, o).pixelsPerCm();
    };
    const crplan::Scene &building = crplan::test::bundledScene("octarm6_geb079.yaml");
    EXPECT_GT(cmPerPixel(building, crplan::Framing::Scene), 4.0 * cmPerPixel(building, crplan::Framing::Reach));
    EXPECT_EQ(cmPerPixel(building, crplan::Framing::Auto), cmPerPixel(building, crplan::Framing::Reach));
    EXPECT_EQ(cmPerPixel(pipe(), crplan::Framing::Auto), cmPerPixel(pipe(), crplan::Framing::Scene));
    EXPECT_THROW(crplan::parseFraming("building", "--frame"), crplan::InputError);
    EXPECT_EQ(crplan::parseFraming("reach", "--frame"), crplan::Framing::Reach);
}
