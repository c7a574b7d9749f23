// Generated problem sets: the same request gives byte-identical files, every problem's start and
// goal are certified in the scene as it is written, every family works for every bundled robot, and
// the scan family's ray-cast map loads as an ordinary octomap scene.
#include "Files.hpp"

#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/problems/ProblemGenerator.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace
{
    namespace fs = std::filesystem;

    crplan::GenerationRequest request(const std::string &family, unsigned count, const std::string &robot = "octarm6")
    {
        crplan::GenerationRequest r;
        r.family = family;
        r.count = count;
        r.robot = robot;
        r.seed = 7;
        r.feasibility.enabled = false; // the planner's attempt is tested once, below
        return r;
    }

    /// Start and goal within the limits and clear of the margin plus the family's slack.
    void expectCertified(const crplan::ProblemManifest &m)
    {
        for (std::size_t i = 0; i < m.problems.size(); ++i)
        {
            const crplan::Scene scene = crplan::loadScene(m.scenePath(i));
            const crplan::CollisionWorld world(scene);
            for (const crplan::Shape *shape : {&scene.start.shape, &scene.goal.shape})
            {
                EXPECT_TRUE(crplan::withinLimits(scene.robot, shape->data())) << m.scenePath(i);
                EXPECT_GT(world.clearance(shape->data()), scene.safetyMargin + m.parameters.at("slack")) << m.scenePath(i);
            }
            EXPECT_EQ(scene.safetyMargin, m.parameters.at("margin"));
        }
    }
} // namespace

TEST(ProblemGenerator, SameRequestGivesByteIdenticalFiles)
{
    for (const char *family : {"pipes", "shelf", "clutter", "opening", "scan"})
    {
        const crplan::test::TempDir a, b;
        const auto first = crplan::generateProblemSet(request(family, 2), a.file("set"));
        crplan::generateProblemSet(request(family, 2), b.file("set"));
        std::size_t files = 0;
        for (const auto &entry : fs::directory_iterator(a.file("set")))
        {
            ++files;
            const fs::path other = fs::path(b.file("set")) / entry.path().filename();
            ASSERT_TRUE(fs::exists(other)) << other;
            EXPECT_EQ(crplan::test::readFile(entry.path()), crplan::test::readFile(other)) << family << ": " << entry.path().filename();
        }
        EXPECT_GE(files, 3u) << family; // two scenes and the manifest (and scan's maps)
        EXPECT_EQ(first.problems.size(), 2u);
        // Another seed gives other scenes.
        auto reseeded = request(family, 1);
        reseeded.seed = 8;
        const crplan::test::TempDir c;
        const auto other = crplan::generateProblemSet(reseeded, c.file("set"));
        EXPECT_NE(crplan::test::readFile(other.scenePath(0)), crplan::test::readFile(first.scenePath(0))) << family;
    }
}

TEST(ProblemGenerator, EveryFamilyCertifiedForEveryRobot)
{
    for (const char *robot : {"octarm6", "two_section", "four_section"})
        for (const char *family : {"pipes", "shelf", "clutter", "opening", "scan"})
        {
            const crplan::test::TempDir dir;
            const auto m = crplan::generateProblemSet(request(family, 2, robot), dir.file("set"));
            EXPECT_EQ(m.family, family);
            SCOPED_TRACE(std::string(robot) + " " + family);
            expectCertified(m);
        }
}

TEST(ProblemGenerator, ScanFamilySensorMapLoadsAsAnOctomapScene)
{
    auto r = request("scan", 1);
    r.parameters = {{"sensor_share", "1"}};
    const crplan::test::TempDir dir;
    const auto m = crplan::generateProblemSet(r, dir.file("set"));
    const crplan::Scene scene = crplan::loadScene(m.scenePath(0));
    ASSERT_EQ(scene.obstacles.size(), 1u);
    EXPECT_EQ(scene.obstacles[0].type, crplan::Obstacle::Type::Octomap);
    EXPECT_EQ(scene.obstacles[0].name, "sensed");
    // The crop of the building instead, when no problem is sensed.
    r.parameters = {{"sensor_share", "0"}};
    const crplan::test::TempDir other;
    const auto crop = crplan::generateProblemSet(r, other.file("set"));
    EXPECT_EQ(crplan::loadScene(crop.scenePath(0)).obstacles.at(0).name, "geb079_crop");
}

TEST(ProblemGenerator, FeasibilityIsTriedAndRecorded)
{
    auto r = request("pipes", 2);
    r.feasibility.enabled = true;
    const crplan::test::TempDir a, b;
    const auto first = crplan::generateProblemSet(r, a.file("set"));
    const auto second = crplan::generateProblemSet(r, b.file("set"));
    for (std::size_t i = 0; i < 2; ++i)
    {
        const auto &f = first.problems[i].feasibility;
        EXPECT_EQ(f.planner, "RRTConnect");
        EXPECT_GT(f.iterations, 0u);
        // An attempt bounded by iterations ends the same way both times.
        EXPECT_EQ(f.feasible, second.problems[i].feasibility.feasible);
        EXPECT_EQ(f.iterations, second.problems[i].feasibility.iterations);
        if (f.feasible)
            EXPECT_LT(f.iterations, r.feasibility.iterations);
    }
    // The manifests differ in the measured times alone.
    const std::regex times("time_s: [^}]*");
    EXPECT_EQ(std::regex_replace(crplan::test::readFile(fs::path(a.file("set")) / "manifest.yaml"), times, ""),
              std::regex_replace(crplan::test::readFile(fs::path(b.file("set")) / "manifest.yaml"), times, ""));
}

TEST(ProblemGenerator, BadRequestsNameTheirInput)
{
    const crplan::test::TempDir dir;
    const auto fails = [&](crplan::GenerationRequest r, const std::string &expected)
    {
        try
        {
            crplan::generateProblemSet(r, dir.file("set"));
            ADD_FAILURE() << "no error, expected " << expected;
        }
        catch (const crplan::InputError &e)
        {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
        }
        EXPECT_FALSE(fs::exists(dir.file("set"))) << expected;
    };
    fails(request("tunnels", 1), "unknown problem family 'tunnels'");
    fails(request("pipes", 0), "--count 0");
    fails(request("pipes", 1, "no_such_robot"), "--robot 'no_such_robot'");
    auto r = request("pipes", 1);
    r.parameters = {{"radius_max", "abc"}};
    fails(r, "--param radius_max=abc: expected a number");
    r.parameters = {{"radius_max", "1e9"}};
    fails(r, "--param radius_max=1e9: must lie in");
    r.parameters = {{"pipes", "2"}};
    fails(r, "family pipes has no such parameter");
    r.parameters = {{"pipes_max", "2.5"}};
    fails(r, "expected a whole number");
    // No room: a hole narrower than the body that must pass it.
    r = request("opening", 1);
    r.parameters = {{"hole", "10"}, {"attempts", "3"}};
    fails(r, "no certified problem for opening_000 in 3 attempts");
}
