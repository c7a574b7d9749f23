// The `crplan` command line itself: a word that is no subcommand is named (issue #18 row 20), a
// number outside its option's range is refused saying the range (issue #26 row 23).
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>

using crplan::test::runCrplan;

TEST(CliUsage, AnUnknownSubcommandOrOptionIsNamedWithTheKnownOnes)
{
    const auto word = runCrplan({"frobnicate"});
    EXPECT_EQ(word.exitCode, 2) << word.describe();
    EXPECT_NE(word.err.find("unknown subcommand 'frobnicate'"), std::string::npos) << word.err;
    EXPECT_NE(word.err.find("plan, planners"), std::string::npos) << word.err;
    const auto option = runCrplan({"--frobnicate"});
    EXPECT_EQ(option.exitCode, 2) << option.describe();
    EXPECT_NE(option.err.find("unknown option '--frobnicate'"), std::string::npos) << option.err;
    // Nothing at all: CLI11's own message.
    const auto nothing = runCrplan({});
    EXPECT_EQ(nothing.exitCode, 2) << nothing.describe();
    EXPECT_NE(nothing.err.find("A subcommand is required"), std::string::npos) << nothing.err;
}

TEST(CliUsage, NumbersOutOfTheirRangeAreRefusedInWords)
{
    // CLI11's own message was "Value 0 not in range 0.000000 to 17976931…" (309 digits).
    crplan::test::TempDir dir;
    const std::string scene = crplan::bundledFile("octarm6_pipe.yaml");
    const std::string config = dir.write("tiny.yaml", "scene: " + scene + "\nplanners: [RRTConnect]\n");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"benchmark", config, "--out", dir.file("b"), "--merge", "0"}, "--merge: must be at least 1 (got 0)"},
        {{"benchmark", config, "--out", dir.file("b"), "--slurm", "--shards", "0"}, "--shards: must be at least 1"},
        {{"thesis-sweep", "--experiment", "planar", "--out", dir.file("s"), "--merge", "-3"},
         "--merge: must be at least 1 (got -3)"},
        {{"voxelize", scene, "--resolution", "0", "-o", dir.file("v.bt")},
         "--resolution: must be a positive finite number"},
        {{"distance-field", scene, "--resolution", "inf", "-o", dir.file("d.field")},
         "--resolution: must be a positive finite number"},
        {{"perf", "--kind", "fk", "--threads", "0"}, "--threads: must be between 1 and 256"},
        {{"perf", "--kind", "fk", "--batch", "nan"}, "--batch: must be between 1 and 10000000"},
        {{"trajectory", "p.json", "--scene", scene, "--rate", "10", "--max-actuator-speed", "0", "-o", dir.file("t.csv")},
         "--max-actuator-speed: must be a positive finite number"},
        {{"teleop", scene, "--input", "joystick", "--duration", "-1"}, "--duration: must be at least 0"}};
    for (const auto &[args, message] : cases)
    {
        const auto r = runCrplan(args);
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_NE(r.err.find(message), std::string::npos) << message << "\n" << r.err;
        EXPECT_EQ(r.err.find("not in range"), std::string::npos) << r.err;
        EXPECT_LT(r.err.size(), 300u) << r.err;
    }
    EXPECT_TRUE(crplan::test::nothingAt(dir.file("b")));
}
