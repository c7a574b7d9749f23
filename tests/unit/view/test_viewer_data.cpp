// The viewer page's data (view/detail/ViewerData): obstacles in world coordinates, every occupied
// voxel, configurations as forward kinematics and the collision world give them, paths in the
// planners' interpolation; and the page holding it safely inside its script element.
#include "Scenes.hpp"

#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/BendingVector.hpp"
#include "crplan/core/InputBounds.hpp"
#include "crplan/view/ViewerPage.hpp"
#include "crplan/view/detail/ExposedFaces.hpp"
#include "crplan/view/detail/ViewerData.hpp"

#include "crplan/core/JonesLimits.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <bitset>
#include <cstdlib>

using crplan::view::detail::viewerData;
using nlohmann::json;

namespace
{
    Eigen::Vector3d vec(const json &p)
    {
        return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
    }
} // namespace

TEST(ViewerData, HoldsEveryVoxelWithAnExposedFaceWhereTheScenePutsIt)
{
    const crplan::Scene &scene = crplan::test::bundledScene("octarm6_pipe_octomap.yaml");
    const crplan::Obstacle &map = scene.obstacles.at(0);
    ASSERT_EQ(map.type, crplan::Obstacle::Type::Octomap);
    // The outermost occupied leaves always show a face, so the written centres span the same box.
    Eigen::AlignedBox3d expected;
    for (auto leaf = map.octree->begin_leafs(); leaf != map.octree->end_leafs(); ++leaf)
        if (map.octree->isNodeOccupied(*leaf))
        {
            const octomap::point3d c = leaf.getCoordinate();
            expected.extend(map.pose * (map.scale * Eigen::Vector3d(c.x(), c.y(), c.z())));
        }
    const auto exposed = crplan::view::detail::exposedLeaves(*map.octree);
    const json data = viewerData(scene, {});
    std::size_t written = 0, faces = 0;
    Eigen::AlignedBox3d box;
    for (const json &group : data["obstacles"][0]["voxels"])
    {
        EXPECT_GT(group["size"].get<double>(), 0.0);
        const json &centres = group["centres"];
        ASSERT_EQ(group["faces"].size(), centres.size() / 3);
        written += centres.size() / 3;
        for (const json &bits : group["faces"])
        {
            EXPECT_GT(bits.get<int>(), 0);
            EXPECT_LT(bits.get<int>(), 64);
            faces += std::bitset<6>(bits.get<unsigned>()).count();
        }
        for (std::size_t k = 0; k < centres.size(); k += 3)
            box.extend(Eigen::Vector3d(centres[k], centres[k + 1], centres[k + 2]));
    }
    EXPECT_EQ(written, exposed.size());
    EXPECT_EQ(faces, crplan::view::detail::faceCount(exposed));
    EXPECT_LT((box.min() - expected.min()).norm(), 1e-3);
    EXPECT_LT((box.max() - expected.max()).norm(), 1e-3);
}

TEST(ViewerData, ConfigurationsAreForwardKinematicsWithTheWorldsClearance)
{
    const crplan::Scene &scene = crplan::test::bundledScene("octarm6_pipe.yaml");
    const json data = viewerData(scene, {});
    ASSERT_EQ(data["configurations"].size(), 2 + scene.waypoints.size());
    const json &goal = data["configurations"].back();
    EXPECT_EQ(goal["label"], "goal");
    EXPECT_EQ(goal["tolerance"].get<double>(), scene.goalTolerance);
    const crplan::Points ends = crplan::forwardKinematics(scene.robot, scene.goal.shape);
    for (std::size_t i = 0; i < ends.size(); ++i)
    {
        EXPECT_LT((vec(goal["state"]["ends"][i]) - ends[i]).norm(), 1e-3);
        // Each section's polyline: where it starts, its arc samples ending at the arc's end-point,
        // then the dead length's middle and end.
        const json &body = goal["state"]["body"][i];
        const std::size_t arcEnd = body.size() - 9;
        EXPECT_LT((vec(json{body[arcEnd], body[arcEnd + 1], body[arcEnd + 2]}) - ends[i]).norm(), 1e-3);
    }
    const crplan::CollisionWorld world(scene);
    EXPECT_DOUBLE_EQ(goal["state"]["clearance"].get<double>(), world.clearance(scene.goal.shape.data()));
    // The body's polylines join: each starts where the previous one ended.
    const json &body = data["configurations"][0]["state"]["body"];
    for (std::size_t i = 1; i < body.size(); ++i)
    {
        const json &before = body[i - 1];
        const std::size_t n = before.size();
        EXPECT_EQ(vec(json{before[n - 3], before[n - 2], before[n - 1]}),
                  vec(json{body[i][0], body[i][1], body[i][2]}));
    }
}

TEST(ViewerData, PathFramesAreTheScenesMotionModelBetweenTheStates)
{
    // docs/motion-model.md §1: by default every actuator length linear; with `interpolation: bending`
    // s and the bending vector linear.
    crplan::Scene scene = crplan::test::bundledScene("octarm6_pipe.yaml");
    const crplan::Shape a = scene.start.shape, b = scene.goal.shape;
    for (const auto model : {crplan::ShapeInterpolation::ActuatorLengths, crplan::ShapeInterpolation::BendingVector})
    {
        scene.interpolation = model;
        const json path = viewerData(scene, {{"p", {a, b}}})["paths"][0];
        const json &stateFrames = path["stateFrames"], &frames = path["frames"];
        ASSERT_EQ(stateFrames.size(), 2u);
        const std::size_t count = stateFrames[1].get<std::size_t>();
        ASSERT_GT(count, 10u) << "start and goal are far apart";
        ASSERT_EQ(frames.size(), count + 1);
        for (std::size_t k = 0; k <= count; ++k)
            for (std::size_t i = 0; i < a.size(); ++i)
            {
                const double t = double(k) / double(count);
                const json &skp = frames[k]["skp"][i];
                const crplan::SectionShape frame{skp[0].get<double>(), skp[1].get<double>(), skp[2].get<double>()};
                if (model == crplan::ShapeInterpolation::BendingVector)
                {
                    const crplan::SectionShape q = crplan::interpolateSection(a[i], b[i], t, scene.motionMode);
                    EXPECT_NEAR(frame.s, q.s, 1e-9) << k;
                    EXPECT_NEAR(frame.kappa, q.kappa, 1e-9) << k;
                    continue;
                }
                const crplan::JonesLimits limits(scene.robot.section(i));
                const auto la = limits.actuatorLengths(a[i]), lb = limits.actuatorLengths(b[i]);
                const auto l = limits.actuatorLengths(frame);
                for (int j = 0; j < 3; ++j)
                    EXPECT_NEAR(l[j], (1.0 - t) * la[j] + t * lb[j], 1e-9) << k;
            }
    }
}

TEST(ViewerData, BadStatesAreInputErrorsNamingThePathAndState)
{
    const crplan::Scene &scene = crplan::test::bundledScene("octarm6_pipe.yaml");
    crplan::Shape nan = scene.start.shape;
    nan[1].kappa = std::nan("");
    const crplan::Shape short_(scene.start.shape.begin(), scene.start.shape.begin() + 2);
    for (const crplan::Shape &bad : {nan, short_})
    {
        try
        {
            viewerData(scene, {{"mine", {scene.start.shape, bad}}});
            ADD_FAILURE() << "no InputError";
        }
        catch (const crplan::InputError &e)
        {
            EXPECT_NE(std::string(e.what()).find("path mine: states[1]"), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(viewerData(scene, {{"empty", {}}}), crplan::InputError);
}

TEST(ViewerData, StatesWhoseBendOverflowsAreInputErrors)
{
    const crplan::Scene &scene = crplan::test::bundledScene("octarm6_pipe.yaml");
    crplan::Shape overflow = scene.start.shape;
    overflow[0] = {1e308, 1e308, 0.0};
    try
    {
        viewerData(scene, {{"big", {scene.start.shape, overflow}}});
        ADD_FAILURE() << "no InputError";
    }
    catch (const crplan::InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find("path big: states[1]: an end-point is not finite"), std::string::npos)
            << e.what();
    }
}

TEST(ViewerData, LongPathsAreDecimatedToTheFrameBound)
{
    if (const char *flag = std::getenv("CRPLAN_SANITIZED"); flag && std::string(flag) == "1")
        GTEST_SKIP() << "a page of the bound's 20,000 frames takes seconds under the sanitizers";
    // A 20,000-state path made a page of 995 MB; more states than the bound show every k-th state
    // and the last, with no frames between states that are not neighbours.
    const crplan::Scene &scene = crplan::test::bundledScene("octarm6_pipe.yaml");
    const std::size_t states = crplan::bounds::viewerFrames + crplan::bounds::viewerFrames / 4;
    std::vector<crplan::Shape> path(states, scene.start.shape);
    for (std::size_t k = 0; k < states; ++k)
        path[k][2].kappa = 1e-3 * double(k % 7);
    const json data = viewerData(scene, {{"long", path}})["paths"][0];
    EXPECT_LE(data["frames"].size(), crplan::bounds::viewerFrames);
    EXPECT_EQ(data["frames"].size(), data["stateFrames"].size());
    EXPECT_EQ(data["label"], "long: one state in 2 of " + std::to_string(states));
    EXPECT_EQ(data["frames"].back()["skp"][2][1].get<double>(), path.back()[2].kappa);
    EXPECT_EQ(data["frames"][1]["skp"][2][1].get<double>(), path[2][2].kappa);
}

TEST(ViewerData, FramesBetweenStatesAreCutToTheFrameBoundFirst)
{
    if (const char *flag = std::getenv("CRPLAN_SANITIZED"); flag && std::string(flag) == "1")
        GTEST_SKIP() << "a page of the bound's 20,000 frames takes seconds under the sanitizers";
    // Start and goal are far apart: 1,000 of them alternating would be about 36,000 frames.
    const crplan::Scene &scene = crplan::test::bundledScene("octarm6_pipe.yaml");
    const std::size_t uncut =
        viewerData(scene, {{"two", {scene.start.shape, scene.goal.shape}}})["paths"][0]["stateFrames"][1];
    std::vector<crplan::Shape> path;
    for (int k = 0; k < 1000; ++k)
        path.push_back(k % 2 ? scene.goal.shape : scene.start.shape);
    ASSERT_GT(1000 + 999 * (uncut - 1), crplan::bounds::viewerFrames);
    const json data = viewerData(scene, {{"far", path}})["paths"][0];
    EXPECT_LE(data["frames"].size(), crplan::bounds::viewerFrames);
    // The largest cap that fits: every edge one frame fewer would not use the bound.
    const std::size_t between = data["stateFrames"][1].get<std::size_t>();
    EXPECT_GT(1000 + 999 * between, crplan::bounds::viewerFrames);
    EXPECT_LT(between, uncut);
    ASSERT_EQ(data["stateFrames"].size(), 1000u);
    EXPECT_EQ(data["label"], "far");
}

TEST(ViewerPage, KeepsAnyLabelInsideTheDataElement)
{
    const crplan::Scene &scene = crplan::test::bundledScene("octarm6_pipe.yaml");
    const std::string label = "</script><script>alert(1)</script> @CRPLAN_PAGE_DATA@";
    const std::string page = crplan::viewerPage(scene, {{label, {scene.start.shape}}});
    const std::string open = "id=\"crplan-data\">";
    const auto begin = page.find(open) + open.size();
    const auto end = page.find("</script>", begin);
    const json data = json::parse(page.substr(begin, end - begin));
    EXPECT_EQ(data["paths"][0]["label"], label);
    EXPECT_EQ(page.find("alert(1)</script>"), std::string::npos);
}
