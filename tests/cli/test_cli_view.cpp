// `crplan view` and `crplan plan --view`, run as subprocesses: a self-contained page holding the
// scene and the paths, and bad input exiting with 2 and writing nothing (the browser tests are in
// tests/browser/).
#include "CliRunner.hpp"
#include "Files.hpp"
#include "PathFiles.hpp"
#include "Scenes.hpp"

#include "crplan/core/Kinematics.hpp"
#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

using crplan::test::nothingAt;
using crplan::test::pathJson;
using crplan::test::readFile;
using crplan::test::runCrplan;

namespace
{
    const std::string pipeScene = crplan::bundledFile("octarm6_pipe.yaml");

    /// The JSON the page's script reads (src/view/viewer.html's crplan-data element).
    nlohmann::json pageData(const std::string &page)
    {
        const std::string open = "<script type=\"application/json\" id=\"crplan-data\">";
        const auto begin = page.find(open);
        if (begin == std::string::npos)
            return nullptr;
        const auto end = page.find("</script>", begin);
        return nlohmann::json::parse(page.substr(begin + open.size(), end - begin - open.size()));
    }

    /// No file is fetched when the page opens: every script is inline.
    bool selfContained(const std::string &page)
    {
        return page.find(" src=\"") == std::string::npos && page.find("<link") == std::string::npos;
    }
} // namespace

TEST(CliView, WritesOnePageWithTheSceneAndEveryPath)
{
    crplan::test::TempDir dir;
    const auto &scene = crplan::test::bundledScene("octarm6_pipe.yaml");
    const std::string first = dir.write("first.json", pathJson({scene.start.shape, scene.goal.shape}, &scene.robot));
    const std::string second = dir.write("second.json", pathJson({scene.goal.shape}));
    const std::string out = dir.file("view.html");
    const auto r = runCrplan({"view", pipeScene, "--path", first, "--path", second, "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const std::string page = readFile(out);
    EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_TRUE(selfContained(page));
    EXPECT_NE(page.find("REVISION=\"111\""), std::string::npos) << "three.js r111 is inlined";
    const nlohmann::json data = pageData(page);
    ASSERT_EQ(data["paths"].size(), 2u);
    EXPECT_EQ(data["paths"][0]["label"], "first");
    EXPECT_EQ(data["paths"][0]["stateFrames"].size(), 2u);
    EXPECT_EQ(data["paths"][1]["label"], "second");
    EXPECT_EQ(data["paths"][1]["frames"].size(), 1u);
    EXPECT_EQ(data["obstacles"].size(), scene.obstacles.size());
    EXPECT_TRUE(crplan::test::temporaryFilesIn(std::filesystem::path(out).parent_path()).empty());
}

TEST(CliView, BadInputExitsWithTwoAndWritesNothing)
{
    crplan::test::TempDir dir;
    const auto &scene = crplan::test::bundledScene("octarm6_pipe.yaml");
    const std::string out = dir.file("view.html");
    const crplan::Robot otherRobot("other", {{20, 30, 2, 1, 3}, {20, 30, 2, 1, 3}, {20, 30, 2, 1, 3}});
    const std::string good = dir.write("good.json", pathJson({scene.start.shape}));
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
        {"a path for another robot", {"--path", dir.write("other.json", pathJson({scene.start.shape}, &otherRobot))}},
        {"NaN", {"--path", dir.write("nan.json", "{\"states\": [{\"skp\": [[NaN, 0, 0], [30, 0, 0], [35, 0, 0]]}]}")}},
        {"null",
         {"--path", dir.write("null.json", "{\"states\": [{\"skp\": [[null, 0, 0], [30, 0, 0], [35, 0, 0]]}]}")}},
        {"wrong section count",
         {"--path", dir.write("two.json", "{\"states\": [{\"skp\": [[30, 0, 0], [30, 0, 0]]}]}")}},
        {"a missing path file", {"--path", dir.file("absent.json")}},
        {"a good path, then a bad one", {"--path", good, "--path", dir.write("bad.json", "{\"states\": [")}}};
    for (const auto &[what, extra] : cases)
    {
        std::vector<std::string> args{"view", pipeScene, "-o", out};
        args.insert(args.end(), extra.begin(), extra.end());
        const auto r = runCrplan(args);
        EXPECT_EQ(r.exitCode, 2) << what << "\n" << r.describe();
        EXPECT_NE(r.err.find("--path"), std::string::npos) << what << "\n" << r.err;
        EXPECT_TRUE(nothingAt(out)) << what;
    }
    const auto notHtml = runCrplan({"view", pipeScene, "-o", dir.file("view.png")});
    EXPECT_EQ(notHtml.exitCode, 2) << notHtml.describe();
    EXPECT_NE(notHtml.err.find(".html"), std::string::npos) << notHtml.err;
    EXPECT_TRUE(nothingAt(dir.file("view.png")));
    const auto noScene = runCrplan({"view", dir.file("absent.yaml"), "-o", out});
    EXPECT_EQ(noScene.exitCode, 2) << noScene.describe();
    EXPECT_TRUE(nothingAt(out));
}

TEST(CliView, PlanWritesTheViewerPageOfItsPath)
{
    crplan::test::TempDir dir;
    const auto bad =
        runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--seed", "5", "--view", dir.file("plan.svg")});
    EXPECT_EQ(bad.exitCode, 2) << bad.describe();
    EXPECT_TRUE(nothingAt(dir.file("plan.svg")));
    const std::string out = dir.file("plan.html"), pathFile = dir.file("plan.json");
    const auto r =
        runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--seed", "5", "--view", out, "--out", pathFile});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const nlohmann::json data = pageData(readFile(out));
    ASSERT_EQ(data["paths"].size(), 1u);
    EXPECT_EQ(data["paths"][0]["label"], "RRTConnect");
    const nlohmann::json planned = nlohmann::json::parse(readFile(pathFile));
    const nlohmann::json &stateFrames = data["paths"][0]["stateFrames"];
    ASSERT_EQ(stateFrames.size(), planned["states"].size());
    for (std::size_t i = 0; i < stateFrames.size(); ++i)
    {
        const nlohmann::json &frame = data["paths"][0]["frames"][stateFrames[i].get<std::size_t>()];
        for (std::size_t j = 0; j < 3; ++j)
            for (std::size_t k = 0; k < 3; ++k)
                EXPECT_NEAR(frame["skp"][j][k].get<double>(), planned["states"][i]["skp"][j][k].get<double>(), 1e-12);
    }
}

namespace
{
    /// A trajectory CSV with the columns t, s{i}, kappa{i}, phi{i}, x{i}, y{i}, z{i} (sections from 1),
    /// end-points on `robot`, and a status column.
    std::string trajectoryCsv(const crplan::Robot &robot, const std::vector<crplan::Shape> &rows)
    {
        std::string csv = "t";
        for (std::size_t i = 1; i <= robot.size(); ++i)
            for (const char *q : {"s", "kappa", "phi", "x", "y", "z"})
                csv += std::string(",") + q + std::to_string(i);
        csv += ",status\n";
        for (std::size_t k = 0; k < rows.size(); ++k)
        {
            csv += std::to_string(0.1 * double(k));
            const crplan::Points ends = crplan::forwardKinematics(robot, rows[k]);
            for (std::size_t i = 0; i < robot.size(); ++i)
                for (const double v :
                     {rows[k][i].s, rows[k][i].kappa, rows[k][i].phi, ends[i].x(), ends[i].y(), ends[i].z()})
                    csv += "," + std::to_string(v);
            csv += ",ok\n";
        }
        return csv;
    }
} // namespace

TEST(CliView, ShowsATrajectoryAsAPathAndRejectsBadOnes)
{
    crplan::test::TempDir dir;
    const auto &scene = crplan::test::bundledScene("octarm6_pipe.yaml");
    const std::vector<crplan::Shape> rows{scene.start.shape, scene.goal.shape};
    const std::string good = dir.write("teleop.csv", trajectoryCsv(scene.robot, rows));
    const std::string out = dir.file("view.html");
    const auto r = runCrplan({"view", pipeScene, "--trajectory", good, "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const nlohmann::json data = pageData(readFile(out));
    ASSERT_EQ(data["paths"].size(), 1u);
    EXPECT_EQ(data["paths"][0]["label"], "teleop");
    EXPECT_EQ(data["paths"][0]["stateFrames"].size(), 2u);

    const crplan::Robot otherRobot("other", {{20, 30, 2, 1, 3}, {20, 30, 2, 1, 3}, {20, 30, 2, 1, 3}});
    std::string nan = trajectoryCsv(scene.robot, rows);
    nan.replace(nan.find(",ok\n") + 4, nan.find(',', nan.find(",ok\n") + 4) - nan.find(",ok\n") - 4, "nan");
    const std::vector<std::pair<std::string, std::string>> bad{
        {"another robot", dir.write("other.csv", trajectoryCsv(otherRobot, rows))},
        {"NaN", dir.write("nan.csv", nan)},
        {"no kappa column", dir.write("cols.csv", "t,s1,phi1,s2,kappa2,phi2,s3,kappa3,phi3\n0,30,0,30,0,0,35,0,0\n")},
        {"header only", dir.write("empty.csv", "t,s1,kappa1,phi1,s2,kappa2,phi2,s3,kappa3,phi3\n")}};
    for (const auto &[what, file] : bad)
    {
        const auto rejected = runCrplan({"view", pipeScene, "--trajectory", file, "-o", out + ".bad.html"});
        EXPECT_EQ(rejected.exitCode, 2) << what << "\n" << rejected.describe();
        EXPECT_NE(rejected.err.find("--trajectory " + file), std::string::npos) << what << "\n" << rejected.err;
        EXPECT_TRUE(nothingAt(out + ".bad.html")) << what;
    }
}

TEST(CliView, ATrajectoryRowWhoseBendOverflowsIsRefusedAsAPathStateIs)
{
    // s1 = kappa1 = 1e308: finite numbers whose arc has no finite end-point (exit 0 before).
    crplan::test::TempDir dir;
    const std::string big = dir.write("big.csv", "t,s1,kappa1,phi1,s2,kappa2,phi2,s3,kappa3,phi3\n"
                                                 "0,30,0,0,30,0,0,35,0,0\n0.1,1e308,1e308,0,30,0,0,35,0,0\n");
    const std::string out = dir.file("view.html");
    const auto r = runCrplan({"view", pipeScene, "--trajectory", big, "-o", out});
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("--trajectory " + big + ": row 3, section 1: the section's end-point is not finite"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(nothingAt(out));
}
