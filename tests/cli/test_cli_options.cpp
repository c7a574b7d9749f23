// One set of options across the commands (issue #25 point 3): -o/--out for every output, --version
// everywhere, --json where a result is printed, planner kinds in the text listing, numbers in JSON as
// numbers, and a reported seed accepted back.
#include "CliRunner.hpp"
#include "Files.hpp"

#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using crplan::test::readFile;
using crplan::test::runCrplan;

namespace
{
    const std::string pipeScene = crplan::bundledFile("octarm6_pipe.yaml");

    /// What `crplan --version` must say: the version CMakeLists.txt declares, and OMPL's.
    std::string declaredVersion()
    {
        const std::string cmake = readFile(std::string(CRPLAN_SOURCE_DIR) + "/CMakeLists.txt");
        std::smatch m;
        EXPECT_TRUE(std::regex_search(cmake, m, std::regex(R"(project\(crplan VERSION ([0-9.]+))")));
        return "crplan " + m[1].str() + " (OMPL 1.5.2)\n";
    }

    /// Lines of a CSV file, its header included.
    std::size_t lineCount(const std::string &text)
    {
        std::size_t lines = 0;
        for (char c : text)
            lines += c == '\n';
        return lines;
    }
} // namespace

TEST(CliOptions, EveryCommandTakesVersionAndEveryOutputIsDashOOrOut)
{
    const std::string version = declaredVersion();
    const auto top = runCrplan({"--version"});
    EXPECT_EQ(top.exitCode, 0) << top.describe();
    EXPECT_EQ(top.out, version);
    for (const std::vector<std::string> &command :
         std::vector<std::vector<std::string>>{{"fk"}, {"ik"}, {"perf"}, {"voxelize"}, {"distance-field"}, {"check"},
                                               {"planners"}, {"plan"}, {"render"}, {"view"}, {"benchmark"},
                                               {"thesis-sweep"}, {"trajectory"}, {"teleop"}})
    {
        std::vector<std::string> args = command;
        args.push_back("--version");
        const auto r = runCrplan(args);
        EXPECT_EQ(r.exitCode, 0) << command[0] << ": " << r.describe();
        EXPECT_EQ(r.out, version) << command[0];
    }
    for (const std::string command :
         {"plan", "render", "view", "voxelize", "distance-field", "benchmark", "thesis-sweep", "trajectory", "teleop"})
    {
        const auto help = runCrplan({command, "--help"});
        EXPECT_NE(help.out.find("-o,--out"), std::string::npos) << command << "\n" << help.out;
        EXPECT_EQ(help.out.find("--output"), std::string::npos) << command << "\n" << help.out;
    }
    // The old spellings went with the one release that never shipped them: refused, exit 2.
    crplan::test::TempDir dir;
    const auto output = runCrplan({"render", pipeScene, "--output", dir.file("p.png")});
    EXPECT_EQ(output.exitCode, 2) << output.describe();
    EXPECT_TRUE(crplan::test::nothingAt(dir.file("p.png")));
    const auto waypoint = runCrplan({"thesis-sweep", "--experiment", "planar", "--no-waypoint", "-o", dir.file("s")});
    EXPECT_EQ(waypoint.exitCode, 2) << waypoint.describe();
    EXPECT_TRUE(crplan::test::nothingAt(dir.file("s")));
}

TEST(CliOptions, PlannersShowTheirKindInTextAndDefaultsAsJsonNumbers)
{
    const auto text = runCrplan({"planners"});
    const auto json = runCrplan({"planners", "--json"});
    ASSERT_EQ(text.exitCode, 0) << text.describe();
    ASSERT_EQ(json.exitCode, 0) << json.describe();
    const nlohmann::json list = nlohmann::json::parse(json.out)["planners"];
    ASSERT_GE(list.size(), 28u);
    for (const auto &planner : list)
    {
        const std::string line = planner["name"].get<std::string>() + " (" + planner["kind"].get<std::string>() + ") — ";
        EXPECT_NE(("\n" + text.out).find("\n" + line), std::string::npos) << line;
        for (const auto &[key, allowed] : planner["allowed"].items())
        {
            const nlohmann::json &value = planner["parameters"][key];
            const std::string domain = allowed;
            if (domain.rfind("an integer", 0) == 0)
                EXPECT_TRUE(value.is_number_integer()) << planner["name"] << " " << key << " = " << value;
            else if (domain.rfind("a number", 0) == 0) // a number, or OMPL's "inf", which JSON has not
                EXPECT_TRUE(value.is_number() || (value.is_string() && std::isinf(std::stod(value.get<std::string>()))))
                    << planner["name"] << " " << key << " = " << value;
            else if (domain == "0, 1, true or false")
                EXPECT_TRUE(value.is_boolean()) << planner["name"] << " " << key << " = " << value;
            else
                EXPECT_TRUE(value.is_string()) << planner["name"] << " " << key << " = " << value;
        }
    }
    EXPECT_NEAR(list[0]["parameters"]["alpha"].get<double>(), std::cos(M_PI / 16), 1e-6); // greedy's α, 6 digits
}

TEST(CliOptions, AReportedSeedRepeatsThePlan)
{
    crplan::test::TempDir dir;
    const auto first = runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--no-waypoints", "--time", "2", "--json",
                                  "-o", dir.file("first.json")});
    ASSERT_EQ(first.exitCode, 0) << first.describe();
    const nlohmann::json summary = nlohmann::json::parse(first.out);
    ASSERT_TRUE(summary["seed"].is_number_unsigned()) << summary["seed"];
    const std::string seed = std::to_string(summary["seed"].get<std::uint64_t>());
    const auto again = runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--no-waypoints", "--time", "2", "--json",
                                  "--seed", seed, "-o", dir.file("again.json")});
    ASSERT_EQ(again.exitCode, 0) << again.describe();
    EXPECT_EQ(nlohmann::json::parse(again.out)["seed"], summary["seed"]);
    EXPECT_EQ(readFile(dir.file("again.json")), readFile(dir.file("first.json")));

    // Every 64-bit seed is one (an unknown planner ends the command after the seed was read) …
    const auto largest = runCrplan({"plan", pipeScene, "--planner", "nonesuch", "--seed", "18446744073709551615"});
    EXPECT_EQ(largest.err.find("--seed"), std::string::npos) << largest.describe();
    // … and nothing else.
    for (const std::string bad : {"-1", "18446744073709551616", "0x10", "+5", "1e3"})
    {
        const auto r = runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--seed", bad});
        EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.describe();
        EXPECT_NE(r.err.find("--seed: must be a whole number from 0 to 18446744073709551615"), std::string::npos)
            << bad << ": " << r.err;
    }
}

TEST(CliOptions, TrajectoryAndTeleopPrintTheirSummaryAsJson)
{
    crplan::test::TempDir dir;
    const auto plan = runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--no-waypoints", "--seed", "1", "-o",
                                 dir.file("path.json")});
    ASSERT_EQ(plan.exitCode, 0) << plan.describe();
    const auto trajectory = runCrplan({"trajectory", dir.file("path.json"), "--scene", pipeScene, "--rate", "20",
                                       "--max-actuator-speed", "5", "-o", dir.file("t.csv"), "--json"});
    ASSERT_EQ(trajectory.exitCode, 0) << trajectory.describe();
    const nlohmann::json t = nlohmann::json::parse(trajectory.out);
    EXPECT_EQ(t["samples"], lineCount(readFile(dir.file("t.csv"))) - 1);
    EXPECT_EQ(t["output"], dir.file("t.csv"));
    EXPECT_GT(t["duration_s"].get<double>(), 0.0);

    const std::string examples = std::string(CRPLAN_SOURCE_DIR) + "/examples/";
    const auto teleop = runCrplan({"teleop", pipeScene, "--input", examples + "teleop_session.csv", "--mapping",
                                   examples + "teleop_mapping.yaml", "--headless", "-o", dir.file("teleop.csv"), "--json"});
    ASSERT_EQ(teleop.exitCode, 0) << teleop.describe();
    const nlohmann::json s = nlohmann::json::parse(teleop.out);
    EXPECT_EQ(s["ticks"], lineCount(readFile(dir.file("teleop.csv"))) - 2); // the header and the start's row
    EXPECT_NEAR(s["duration_s"].get<double>(), s["ticks"].get<double>() / 100.0, 1e-9);
    EXPECT_EQ(s["output"], dir.file("teleop.csv"));
    const auto both = runCrplan({"teleop", pipeScene, "--input", examples + "teleop_session.csv", "--headless", "--json",
                                 "--json-lines"});
    EXPECT_EQ(both.exitCode, 2) << both.describe();
}
