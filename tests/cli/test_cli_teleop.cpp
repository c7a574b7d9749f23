// `crplan teleop`, run as a subprocess: the bundled recorded session replayed in simulated time,
// byte-identical twice, within the limits throughout and through every mode and section run;
// bad input files and options exit with 2; the live window under Xvfb, read back as a screenshot.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "PngImage.hpp"
#include "crplan/teleop/TrajectoryFile.hpp"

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
    const std::vector<crplan::Shape> shapes = crplan::readTrajectoryFile(robot, out);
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
    if (crplan::io::findOnPath("xvfb-run").empty())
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

namespace
{
    const std::string inputHeader = "axis0,axis1,axis2,button0,button1,button2,button3,button4,hat\n";

    crplan::test::CliResult replayInput(const std::string &input, std::vector<std::string> extra = {})
    {
        std::vector<std::string> args{"teleop", pipeScene, "--input", input, "--mapping", mapping, "--headless"};
        args.insert(args.end(), extra.begin(), extra.end());
        return runCrplan(args);
    }
} // namespace

TEST(CliTeleop, SpecialInputFilesAreRefusedAndLongLinesQuotedShort)
{
    // /dev/zero was read to 4.2 GB before "no header line"; a 10 MB bad header was echoed whole.
    for (const std::string device : {"/dev/zero", "/dev/null"})
    {
        const auto r = replayInput(device);
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_NE(r.err.find("--input " + device + ": cannot read (not a regular file)"), std::string::npos) << r.err;
    }
    crplan::test::TempDir dir;
    const auto badHeader = replayInput(dir.write("header.csv", std::string(20000, 'x') + "\n0\n"));
    EXPECT_EQ(badHeader.exitCode, 2) << badHeader.describe();
    EXPECT_NE(badHeader.err.find("header.csv:1: expected the header"), std::string::npos) << badHeader.err;
    EXPECT_LT(badHeader.err.size(), 400u) << badHeader.err;
    const auto endless = replayInput(dir.write("line.csv", inputHeader + std::string(100000, '0')));
    EXPECT_EQ(endless.exitCode, 2) << endless.describe();
    EXPECT_NE(endless.err.find("line.csv:2: longer than 65536 bytes"), std::string::npos) << endless.err;
    EXPECT_LT(endless.err.size(), 400u) << endless.err;
}

TEST(CliTeleop, ANulInsideAFieldIsNamedByLineAndField)
{
    crplan::test::TempDir dir;
    const std::string row = std::string("5\0garbage", 9) + ",0,0,0,0,0,0,0,0\n";
    const auto r = replayInput(dir.write("nul.csv", inputHeader + "0,0,0,0,0,0,0,0,0\n" + row), {"--out", dir.file("o.csv")});
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("nul.csv:3: axis0: '5\\x00garbage' is not a finite number"), std::string::npos) << r.err;
    EXPECT_TRUE(nothingAt(dir.file("o.csv")));
    const std::string hat = "0,0,0,0,0,0,0,0," + std::string("1\0", 2) + "\n";
    const auto h = replayInput(dir.write("hat.csv", inputHeader + hat));
    EXPECT_EQ(h.exitCode, 2) << h.describe();
    EXPECT_NE(h.err.find("hat.csv:2: hat"), std::string::npos) << h.err;
}

TEST(CliTeleop, RatesOutsideTheBoundsAreRefused)
{
    // 1e-300 gave a decreasing t column, 5e-324 inf, 1e308 all zeros, each with exit 0.
    crplan::test::TempDir dir;
    for (const std::string rate : {"1e-300", "5e-324", "1e308", "0", "-1", "nan", "inf"})
    {
        const auto r = replay(dir.file("o.csv"), {"--rate", rate});
        EXPECT_EQ(r.exitCode, 2) << rate << "\n" << r.describe();
        EXPECT_NE(r.err.find("--rate: must be between 0.001 and 1000000"), std::string::npos) << rate << "\n" << r.err;
        EXPECT_TRUE(nothingAt(dir.file("o.csv"))) << rate;
    }
    // The bounds themselves give finite, increasing times.
    for (const std::string rate : {"0.001", "1000000"})
    {
        const auto r = replay(dir.file(rate + ".csv"), {"--rate", rate});
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        const auto table = rows(readFile(dir.file(rate + ".csv")));
        const std::size_t t = column(table.front(), "t");
        for (std::size_t k = 2; k < table.size(); ++k)
            ASSERT_EQ(std::stod(table[k][t]), double(k - 1) / std::stod(rate)) << rate << " row " << k;
    }
}

TEST(CliTeleop, AliasesInAMappingExpandBoundedly)
{
    // Nine levels of ten aliases ("billion laughs") under an unknown key took minutes.
    crplan::test::TempDir dir;
    std::string yaml = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int level = 1; level <= 9; ++level)
    {
        const std::string previous = "*a" + std::to_string(level - 1);
        yaml += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [" + previous;
        for (int k = 1; k < 10; ++k)
            yaml += ", " + previous;
        yaml += "]\n";
    }
    const auto r =
        runCrplan({"teleop", pipeScene, "--input", session, "--mapping", dir.write("laughs.yaml", yaml), "--headless"});
    EXPECT_EQ(r.exitCode, 2) << r.describe();
    EXPECT_NE(r.err.find("laughs.yaml: line"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("aliases expand it to more than"), std::string::npos) << r.err;
}
