// Input files at the command line (environments/README.md): maps load silently, and a directory or a
// key given twice exits with 2 naming the file, creating nothing.
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

using crplan::test::runCrplan;
using crplan::test::TempDir;

namespace
{
    const std::string skp = "30 0 0; 30 0 0; 35 0 0";

    void expectRejectedNaming(const crplan::test::CliResult &r, const std::string &file, const std::string &why)
    {
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_NE(r.err.find(file), std::string::npos) << r.describe();
        EXPECT_NE(r.err.find(why), std::string::npos) << r.describe();
    }
} // namespace

TEST(CliStrictReaders, LoadingAMapPrintsNothingOnStderr)
{
    const auto r = runCrplan({"check", crplan::bundledFile("octarm6_pipe_octomap.yaml"), "--skp", skp});
    EXPECT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_EQ(r.err, "") << r.describe();
}

TEST(CliStrictReaders, ADirectoryGivenAsAnInputFileExitsWithTwoNamingIt)
{
    const TempDir dir;
    const std::string folder = dir.file("input.json");
    std::filesystem::create_directory(folder);
    expectRejectedNaming(runCrplan({"render", crplan::bundledFile("octarm6_pipe.yaml"), "--path", folder, "-o",
                                    dir.file("out.png")}),
                         folder, "directory");
    expectRejectedNaming(runCrplan({"benchmark", folder, "--out", dir.file("out")}), folder, "directory");
    expectRejectedNaming(runCrplan({"check", folder, "--skp", skp}), folder, "directory");
    EXPECT_FALSE(std::filesystem::exists(dir.file("out.png")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST(CliStrictReaders, AKeyGivenTwiceExitsWithTwoNamingBoth)
{
    const TempDir dir;
    const std::string config = dir.write("twice.yaml", "name: twice\nruns: 5\nruns: 50\n");
    expectRejectedNaming(runCrplan({"benchmark", config, "--out", dir.file("out")}), "twice.yaml",
                         "'runs' given twice (line 2 and line 3)");
    EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST(CliStrictReaders, APathWhoseBendOverflowsExitsWithTwoNamingTheRow)
{
    const TempDir dir;
    const std::string path =
        dir.write("bend.json", "{\"states\": [{\"skp\": [[30, 0, 0], [30, 1e308, 0], [35, 0, 0]]}]}");
    const std::string out = dir.file("out.png");
    expectRejectedNaming(runCrplan({"render", crplan::bundledFile("octarm6_pipe.yaml"), "--path", path, "-o", out}),
                         "--path " + path + ": states[0].skp[1]", "not finite");
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliStrictReaders, GeometryThatOverflowsIsRejectedByEveryCommandNamingFileAndKey)
{
    const TempDir dir;
    const std::string robot = crplan::bundledFile("robots/octarm6.yaml");
    const std::string start = "start: {skp: [[30, 0, 0], [30, 0, 0], [35, 0, 0]]}\n";
    const std::string goal = "goal: {skp: [[30, 0.01, 0], [30, 0, 0], [35, 0, 0]], tolerance: 5}\n";
    const auto sceneWith = [&](const std::string &name, const std::string &obstacle) {
        return dir.write(name, "robot: " + robot + "\nobstacles:\n  - " + obstacle + "\n" + start + goal);
    };
    const std::string axis =
        sceneWith("axis.yaml", "{type: cylinder, center: [0, 50, 50], axis: [1e300, 1e300, 1e300], radius: 1, length: 2}");
    const std::string scale = sceneWith("scale.yaml", "{type: mesh, file: " +
                                                          crplan::bundledFile("meshes/rock.stl") + ", scale: 1e308}");
    for (const auto &[scene, key] : {std::pair{axis, std::string("obstacles[0].axis")}, {scale, "obstacles[0].scale"}})
    {
        const std::string out = dir.file("out");
        expectRejectedNaming(runCrplan({"check", scene, "--skp", skp}), scene + ": " + key, "overflows");
        expectRejectedNaming(runCrplan({"plan", scene, "--planner", "RRTConnect", "--time", "1"}), scene + ": " + key,
                             "overflows");
        expectRejectedNaming(runCrplan({"render", scene, "-o", out + ".png"}), scene + ": " + key, "overflows");
        expectRejectedNaming(runCrplan({"voxelize", scene, "-o", out + ".bt"}), scene + ": " + key, "overflows");
        expectRejectedNaming(runCrplan({"view", scene, "-o", out + ".html"}), scene + ": " + key, "overflows");
        for (const char *extension : {".png", ".bt", ".html"})
            EXPECT_FALSE(std::filesystem::exists(out + extension)) << extension;
    }
}
