// `crplan teleop`, run as a subprocess: the bundled recorded session replayed in simulated time,
// byte-identical twice, within the limits throughout and through every mode and section run;
// bad input files and options exit with 2; the live window under Xvfb, read back as a screenshot.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "PngImage.hpp"
#include "TrajectoryFile.hpp"

#include "crplan/core/JonesLimits.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using crplan::test::nothingAt;
using crplan::test::readFile;
using crplan::test::runCrplan;

namespace
{
    const std::string pipeScene = crplan::bundledFile("octarm6_pipe.yaml");
    const std::string session = std::string(CRPLAN_SOURCE_DIR) + "/examples/teleop_session.csv";
    const std::string mapping = std::string(CRPLAN_SOURCE_DIR) + "/examples/teleop_mapping.yaml";

    std::vector<std::vector<std::string>> rows(const std::string &csv)
    {
        std::vector<std::vector<std::string>> out;
        std::stringstream in(csv);
        std::string line;
        while (std::getline(in, line))
        {
            std::vector<std::string> fields;
            std::stringstream row(line);
            std::string field;
            while (std::getline(row, field, ','))
                fields.push_back(field);
            out.push_back(fields);
        }
        return out;
    }

    std::size_t column(const std::vector<std::string> &header, const std::string &name)
    {
        for (std::size_t c = 0; c < header.size(); ++c)
            if (header[c] == name)
                return c;
        ADD_FAILURE() << "no column " << name;
        return 0;
    }

    crplan::test::CliResult replay(const std::string &out, std::vector<std::string> extra = {})
    {
        std::vector<std::string> args{"teleop", pipeScene,    "--input", session, "--mapping",
                                      mapping,  "--headless", "--out",   out};
        args.insert(args.end(), extra.begin(), extra.end());
        return runCrplan(args);
    }
} // namespace

TEST(CliTeleop, RecordedSessionReplaysByteIdenticallyWithinTheLimits)
{
    crplan::test::TempDir dir;
    const auto first = replay(dir.file("a.csv"));
    ASSERT_EQ(first.exitCode, 0) << first.describe();
    const auto second = replay(dir.file("b.csv"));
    ASSERT_EQ(second.exitCode, 0) << second.describe();
    const std::string text = readFile(dir.file("a.csv"));
    EXPECT_EQ(text, readFile(dir.file("b.csv")));

    const auto table = rows(text);
    ASSERT_EQ(table.size(), 1u + 1u + 6000u); // header, the start, one row per tick
    const auto &header = table.front();
    EXPECT_EQ(table.back()[column(header, "t")], "60");
    std::set<std::string> modes, runs;
    double largestBend = 0.0;
    for (std::size_t r = 1; r < table.size(); ++r)
    {
        ASSERT_EQ(table[r][column(header, "within_limits")], "1") << "row " << r;
        modes.insert(table[r][column(header, "mode")]);
        runs.insert(table[r][column(header, "active")]);
        for (const char *kappa : {"kappa1", "kappa2", "kappa3"})
            largestBend = std::max(largestBend, std::stod(table[r][column(header, kappa)]));
    }
    EXPECT_EQ(modes, (std::set<std::string>{"coupled", "independent", "position"}));
    EXPECT_EQ(runs, (std::set<std::string>{"1-1", "1-2", "2-3", "2-2", "3-3", "1-3"}));
    EXPECT_GT(largestBend, 0.01);
}

TEST(CliTeleop, EveryReplayedRowReReadsWithinTheJonesLimits)
{
    // The session clamps κ onto κ_max over a thousand times; written with ten significant digits,
    // 73 of those rows read back a few 1e-12 beyond κ_max. Written exactly, each row reads back as
    // the shape the controller checked, so "within_limits = 1" holds for what a driver reads.
    crplan::test::TempDir dir;
    const std::string out = dir.file("t.csv");
    const auto r = runCrplan({"teleop", pipeScene, "--input", session, "--headless", "--out", out});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    ASSERT_NE(r.out.find("clamped"), std::string::npos) << r.out;
    const crplan::Robot robot = crplan::loadScene(pipeScene).robot;
    const std::vector<crplan::Shape> shapes = crplan::cli::readTrajectoryFile(robot, out);
    const auto table = rows(readFile(out));
    ASSERT_EQ(shapes.size() + 1, table.size());
    std::size_t onTheLimit = 0;
    for (std::size_t k = 0; k < shapes.size(); ++k)
    {
        ASSERT_EQ(table[k + 1][column(table.front(), "within_limits")], "1") << "row " << k + 1;
        EXPECT_TRUE(crplan::withinLimits(robot, shapes[k].data())) << "row " << k + 1;
        for (std::size_t i = 0; i < robot.size(); ++i)
            onTheLimit += crplan::JonesLimits(robot.section(i)).kappaMax(shapes[k][i].s, shapes[k][i].phi) -
                              shapes[k][i].kappa <
                          1e-9;
    }
    EXPECT_GT(onTheLimit, 100u); // the clamp's rows are there, on κ_max to the rounding
}

TEST(CliTeleop, TheScenesSafetyMarginIsKeptAsContactIs)
{
    // The pipe scene with a 14 cm margin (the start clears the pipe by 17 cm, the unguarded session
    // comes within 12.1 cm): the guard refuses every step that would come within it, so every
    // commanded shape keeps more than the margin, and steps are refused that were not without it.
    crplan::test::TempDir dir;
    const std::string scene = dir.file("pipe_margin.yaml");
    std::ofstream(scene) << "robot: " << crplan::bundledFile("robots/octarm6.yaml") << "\n"
                         << "obstacles: [{type: cylinder, center: [0, -30, 80], axis: [1, 0, 0], radius: 8.5, length: .inf}]\n"
                         << "start: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}\n"
                         << "goal: {xyz: [[0, -3, 35], [0, -29, 58], [0, -65, 81]]}\n"
                         << "safety_margin: 14\n";
    const auto refusals = [&](const std::string &sceneFile, double margin)
    {
        const std::string out = dir.file("margin.csv");
        const auto r = runCrplan({"teleop", sceneFile, "--input", session, "--mapping", mapping, "--headless",
                                  "--out", out});
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        const auto table = rows(readFile(out));
        std::size_t refused = 0;
        for (std::size_t row = 1; row < table.size(); ++row)
        {
            EXPECT_GT(std::stod(table[row][column(table.front(), "clearance")]), margin) << "row " << row;
            refused += table[row][column(table.front(), "refused")] == "1";
        }
        return refused;
    };
    EXPECT_GT(refusals(scene, 14.0), refusals(pipeScene, 0.0));
}

TEST(CliTeleop, JsonLinesOnStdoutCarryTheTrajectoryRows)
{
    // For a robot driver: one JSON object per sample on stdout, the CSV's columns as keys, the
    // same values; the summary moves to stderr.
    crplan::test::TempDir dir;
    const auto r = replay(dir.file("traj.csv"), {"--json-lines"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const auto table = rows(readFile(dir.file("traj.csv")));
    std::stringstream out(r.out);
    std::size_t row = 1;
    for (std::string line; std::getline(out, line); ++row)
    {
        ASSERT_LT(row, table.size());
        const auto sample = nlohmann::json::parse(line);
        ASSERT_EQ(sample.size(), table.front().size());
        for (const char *key : {"t", "s1", "kappa3", "x2", "l1_3", "clearance"})
            EXPECT_DOUBLE_EQ(sample[key].get<double>(), std::stod(table[row][column(table.front(), key)])) << key;
        EXPECT_EQ(sample["mode"], table[row][column(table.front(), "mode")]);
    }
    EXPECT_EQ(row, table.size());
    EXPECT_NE(r.err.find("ticks"), std::string::npos);
}

TEST(CliTeleop, RateIsSimulatedTime)
{
    crplan::test::TempDir dir;
    const auto r = replay(dir.file("slow.csv"), {"--rate", "50"});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    EXPECT_EQ(rows(readFile(dir.file("slow.csv"))).back().front(), "120");
}

TEST(CliTeleop, BadInputFilesAndOptionsExitWithTwo)
{
    crplan::test::TempDir dir;
    const std::string shortLine =
        dir.write("short.csv", "axis0,axis1,axis2,button0,button1,button2,button3,button4,hat\n"
                               "0,0,0,0,0,0,0,0,0\n0,0,0,0\n");
    const std::string out = dir.file("out.csv");
    auto r = runCrplan({"teleop", pipeScene, "--input", shortLine, "--mapping", mapping, "--headless", "--out", out});
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("short.csv:3"), std::string::npos) << r.err;
    EXPECT_TRUE(nothingAt(out));

    const std::string badMapping = dir.write("mapping.yaml", "buttons: {fire: 1}\n");
    r = runCrplan({"teleop", pipeScene, "--input", session, "--mapping", badMapping, "--headless", "--out", out});
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("fire"), std::string::npos) << r.err;

    r = runCrplan({"teleop", pipeScene, "--input", session, "--mode", "turbo", "--headless"});
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("turbo"), std::string::npos) << r.err;
    EXPECT_TRUE(nothingAt(out));
}

namespace
{
    /// One second at 60 ticks per second of the mapping's stick held at (x, y), raw.
    std::string heldStick(int x, int y)
    {
        std::string text = "axis0,axis1,axis2,button0,button1,button2,button3,button4,hat\n";
        for (int n = 0; n < 60; ++n)
            text += std::to_string(x) + "," + std::to_string(y) + ",0,0,0,0,0,0,0\n";
        return text;
    }

    /// How many pixels of two same-sized pictures differ.
    int differingPixels(const crplan::test::PngImage &a, const crplan::test::PngImage &b)
    {
        int count = 0;
        for (int row = 0; row < a.height(); ++row)
            for (int col = 0; col < a.width(); ++col)
            {
                const auto p = a.at(col, row), q = b.at(col, row);
                count += p.r != q.r || p.g != q.g || p.b != q.b;
            }
        return count;
    }
} // namespace

TEST(CliTeleop, LiveWindowUnderXvfbShowsTheArmMoving)
{
#ifndef CRPLAN_HAVE_SDL2
    GTEST_SKIP() << "built without SDL2";
#endif
    if (crplan::cli::findOnPath("xvfb-run").empty())
        GTEST_SKIP() << "xvfb-run not found (Debian's xvfb)";
    crplan::test::TempDir dir;
    const auto shoot = [&](const std::string &name, int x, int y)
    {
        const std::string shot = dir.file(name + ".png");
        // Leak checking is off for the window: SDL's X11 driver, loaded and unloaded with dlopen,
        // and D-Bus keep allocations that LeakSanitizer reports without a module to suppress.
        const auto r = crplan::test::runCommand(
            {"xvfb-run", "-a", "env", "ASAN_OPTIONS=detect_leaks=0", CRPLAN_CLI, "teleop", pipeScene, "--input",
             dir.write(name + ".csv", heldStick(x, y)), "--mapping", mapping, "--rate", "60", "--screenshot", shot});
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        return shot;
    };
    const crplan::test::PngImage centred(shoot("centred", 0, 0));
    const crplan::test::PngImage pushed(shoot("pushed", 32767, 0));
    const crplan::test::PngImage again(shoot("again", 32767, 0));
    EXPECT_EQ(centred.width(), 1200);
    EXPECT_EQ(centred.height(), 500);
    // The bent arm is drawn elsewhere than the straight one, and the same input draws the same window.
    EXPECT_GT(differingPixels(centred, pushed), 500);
    EXPECT_EQ(differingPixels(pushed, again), 0);
}
