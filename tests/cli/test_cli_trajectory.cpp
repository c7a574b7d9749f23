// `crplan trajectory`, run as a subprocess: a planned path turned into a timed CSV that starts and
// ends at the path's ends and keeps the speed, acceleration and Jones limits; a path that leaves
// the limits or touches an obstacle is reported by segment, with nothing written.
#include "CliRunner.hpp"
#include "Files.hpp"
#include "crplan/experiment/PathFile.hpp"
#include "crplan/teleop/TrajectoryCsv.hpp"
#include "crplan/teleop/TrajectoryFile.hpp"

#include "crplan/core/JonesLimits.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/teleop/ActuatorTrajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using crplan::test::nothingAt;
using crplan::test::runCrplan;

namespace
{
    const std::string pipeScene = crplan::bundledFile("octarm6_pipe.yaml");

    struct Csv
    {
        std::vector<std::string> header;
        std::vector<std::vector<std::string>> rows;

        std::size_t column(const std::string &name) const
        {
            for (std::size_t c = 0; c < header.size(); ++c)
                if (header[c] == name)
                    return c;
            ADD_FAILURE() << "no column " << name;
            return 0;
        }

        double number(std::size_t row, const std::string &name) const { return std::stod(rows[row][column(name)]); }
    };

    std::vector<std::string> fields(const std::string &line)
    {
        std::vector<std::string> out;
        std::stringstream in(line);
        std::string field;
        while (std::getline(in, field, ','))
            out.push_back(field);
        return out;
    }

    Csv readCsv(const std::string &path)
    {
        std::stringstream in(crplan::test::readFile(path));
        std::string line;
        Csv csv;
        std::getline(in, line);
        csv.header = fields(line);
        while (std::getline(in, line))
            csv.rows.push_back(fields(line));
        return csv;
    }

    /// The largest first and second differences of any actuator column, at rest before and after.
    std::pair<double, double> actuatorDifferences(const Csv &csv)
    {
        double first = 0.0, second = 0.0;
        for (int i = 1; i <= 3; ++i)
            for (int j = 1; j <= 3; ++j)
            {
                const std::string name = "l" + std::to_string(i) + "_" + std::to_string(j);
                std::vector<double> l{csv.number(0, name)};
                for (std::size_t r = 0; r < csv.rows.size(); ++r)
                    l.push_back(csv.number(r, name));
                l.push_back(l.back());
                for (std::size_t k = 1; k < l.size(); ++k)
                    first = std::max(first, std::abs(l[k] - l[k - 1]));
                for (std::size_t k = 1; k + 1 < l.size(); ++k)
                    second = std::max(second, std::abs(l[k + 1] - 2.0 * l[k] + l[k - 1]));
            }
        return {first, second};
    }

    std::string pathFile(const crplan::test::TempDir &dir, const std::string &states)
    {
        return dir.write("path.json", "{\"states\": [" + states + "]}");
    }

    const std::string straight = R"({"skp": [[30, 0, 0], [30, 0, 0], [35, 0, 0]]})";

    /// Whether two shapes are the same doubles, bit for bit (-0 and 0 differ).
    bool sameBits(const crplan::Shape &a, const crplan::Shape &b)
    {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            for (const auto member : {&crplan::SectionShape::s, &crplan::SectionShape::kappa, &crplan::SectionShape::phi})
                if (std::memcmp(&(a[i].*member), &(b[i].*member), sizeof(double)) != 0)
                    return false;
        return true;
    }
} // namespace

TEST(CliTrajectory, PlannedPathBecomesATimedCsvWithinEveryLimit)
{
    crplan::test::TempDir dir;
    for (const std::string interpolation : {"actuator", "bending"})
    {
        // Planned in one motion model, executed in the same one (the path file's, by default).
        const std::string path = dir.file("path_" + interpolation + ".json");
        const auto plan = runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--seed", "1", "--interpolation",
                                     interpolation, "--out", path});
        ASSERT_EQ(plan.exitCode, 0) << plan.describe();
        const std::string out = dir.file("traj_" + interpolation + ".csv");
        const auto r = runCrplan({"trajectory", path, "--scene", pipeScene, "--rate", "50", "--max-actuator-speed", "2",
                                  "--max-actuator-accel", "5", "-o", out});
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        const Csv csv = readCsv(out);
        ASSERT_GT(csv.rows.size(), 10u);
        EXPECT_EQ(csv.header.front(), "t");
        EXPECT_EQ(csv.header.back(), "refused");
        EXPECT_EQ(csv.header.size(), 1u + 3u * 9u + 6u);
        // Starts at the scene's start (the plan's first state): straight, s = 30, 30, 35.
        EXPECT_EQ(csv.number(0, "t"), 0.0);
        EXPECT_NEAR(csv.number(0, "z3"), 107.0, 1e-6);
        for (std::size_t k = 1; k < csv.rows.size(); ++k)
            ASSERT_NEAR(csv.number(k, "t") - csv.number(k - 1, "t"), 0.02, 1e-6);
        for (std::size_t k = 0; k < csv.rows.size(); ++k)
        {
            ASSERT_EQ(csv.rows[k][csv.column("within_limits")], "1") << k;
            ASSERT_GT(csv.number(k, "clearance"), 0.0) << k;
        }
        const auto [first, second] = actuatorDifferences(csv);
        EXPECT_LE(first, 2.0 / 50.0 + 1e-8) << interpolation;
        EXPECT_LE(second, 5.0 / 2500.0 + 1e-8) << interpolation;
        // The other model would execute motions that were never certified: refused.
        const std::string other = interpolation == "actuator" ? "bending" : "actuator";
        const auto mismatch = runCrplan({"trajectory", path, "--scene", pipeScene, "--interpolation", other, "--rate",
                                         "50", "--max-actuator-speed", "2", "-o", dir.file("other.csv")});
        EXPECT_EQ(mismatch.exitCode, 2) << mismatch.describe();
        EXPECT_NE(mismatch.err.find("certified with " + interpolation), std::string::npos) << mismatch.err;
        EXPECT_TRUE(crplan::test::nothingAt(dir.file("other.csv")));
    }
}

TEST(CliTrajectory, StateOutsideTheLimitsIsReportedByItsSegmentAndNothingIsWritten)
{
    crplan::test::TempDir dir;
    const std::string path =
        pathFile(dir, straight + "," + straight + R"(, {"skp": [[30, 0.5, 0], [30, 0, 0], [35, 0, 0]]})");
    const std::string out = dir.file("traj.csv");
    const auto r = runCrplan({"trajectory", path, "--scene", pipeScene, "--interpolation", "bending", "--rate", "20",
                              "--max-actuator-speed", "5", "-o", out});
    EXPECT_EQ(r.exitCode, 1) << r.describe();
    EXPECT_NE(r.err.find("segment 1 (path states 1 to 2)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("kappa_max"), std::string::npos) << r.err;
    EXPECT_TRUE(nothingAt(out));
}

TEST(CliTrajectory, CollidingSegmentIsReportedAndNothingIsWritten)
{
    // Bending the middle section towards the pipe (φ = −π/2) touches it near κ = 0.02.
    crplan::test::TempDir dir;
    const std::string path = pathFile(dir, straight + R"(, {"skp": [[30, 0, 0], [30, 0.03, -1.5708], [35, 0, 0]]})");
    const std::string out = dir.file("traj.csv");
    const auto r =
        runCrplan({"trajectory", path, "--scene", pipeScene, "--rate", "20", "--max-actuator-speed", "5", "-o", out});
    EXPECT_EQ(r.exitCode, 1) << r.describe();
    EXPECT_NE(r.err.find("segment 0"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("obstacle"), std::string::npos) << r.err;
    EXPECT_TRUE(nothingAt(out));
}

TEST(CliTrajectory, BadOptionsExitWithTwo)
{
    crplan::test::TempDir dir;
    const std::string path = pathFile(dir, straight);
    const std::string out = dir.file("traj.csv");
    for (const std::vector<std::string> &bad :
         {std::vector<std::string>{"--rate", "0", "--max-actuator-speed", "1"},
          {"--rate", "10", "--max-actuator-speed", "-1"},
          {"--rate", "10", "--max-actuator-speed", "1", "--max-actuator-accel", "0"},
          {"--rate", "10", "--max-actuator-speed", "1", "--interpolation", "spline"}})
    {
        std::vector<std::string> args{"trajectory", path, "--scene", pipeScene, "-o", out};
        args.insert(args.end(), bad.begin(), bad.end());
        const auto r = runCrplan(args);
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_TRUE(nothingAt(out));
    }
}

TEST(CliTrajectory, PlanningWithActuatorInterpolationGivesPathsWithinTheLimits)
{
    crplan::test::TempDir dir;
    const std::string path = dir.file("path.json");
    const auto plan = runCrplan(
        {"plan", pipeScene, "--planner", "RRTConnect", "--seed", "2", "--interpolation", "actuator", "--out", path});
    ASSERT_EQ(plan.exitCode, 0) << plan.describe();
    const auto r = runCrplan({"trajectory", path, "--scene", pipeScene, "--rate", "20", "--max-actuator-speed", "5",
                              "-o", dir.file("traj.csv")});
    // The planner's edges were checked at the motion validator's resolution, the trajectory's
    // samples are denser: they may find a contact it stepped over, but never a limit.
    EXPECT_TRUE(r.exitCode == 0 || r.err.find("obstacle") != std::string::npos) << r.describe();
    EXPECT_EQ(r.err.find("kappa_max"), std::string::npos) << r.describe();

    const auto bad = runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--interpolation", "spline"});
    EXPECT_EQ(bad.exitCode, 2) << bad.describe();
    EXPECT_NE(bad.err.find("spline"), std::string::npos) << bad.err;
}

TEST(CliTrajectory, CsvReReadsBitIdenticallyToTheSamples)
{
    // `trajectory` on a planned path, against the samples timeParameterise makes here from the
    // same path file: every row reads back as its sample to the last bit (ten significant digits
    // did not), so what was checked is what a driver sends.
    crplan::test::TempDir dir;
    const std::string path = dir.file("path.json"), out = dir.file("traj.csv");
    ASSERT_EQ(runCrplan({"plan", pipeScene, "--planner", "RRTConnect", "--seed", "1", "--out", path}).exitCode, 0);
    const auto r = runCrplan({"trajectory", path, "--scene", pipeScene, "--interpolation", "actuator", "--rate", "100",
                              "--max-actuator-speed", "5", "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const crplan::Scene scene = crplan::loadScene(pipeScene);
    const auto samples = crplan::timeParameterise(scene.robot, scene.motionMode, crplan::readPathFile(scene.robot, path),
                                                  crplan::ShapeInterpolation::ActuatorLengths, {100.0, 5.0, std::nullopt});
    const std::vector<crplan::Shape> reread = crplan::readTrajectoryFile(scene.robot, out);
    ASSERT_EQ(reread.size(), samples.size());
    const Csv csv = readCsv(out);
    for (std::size_t k = 0; k < samples.size(); ++k)
    {
        ASSERT_TRUE(sameBits(reread[k], samples[k].shape)) << "row " << k + 2;
        ASSERT_EQ(csv.number(k, "t"), samples[k].t) << "row " << k + 2;
    }
}

TEST(CliTrajectory, CsvRowsOfAwkwardShapesReadBackBitForBit)
{
    // κ on κ_max as kappaMax gives it, −0, subnormal and tiny κ, thirds: each reads back as itself.
    const crplan::Robot robot = crplan::loadScene(pipeScene).robot;
    const crplan::JonesLimits first(robot.section(0));
    const double onLimit = first.kappaMax(31.0 / 3.0 + 20.0, 1.0 / 3.0);
    const std::vector<crplan::Shape> shapes{
        {{31.0 / 3.0 + 20.0, onLimit, 1.0 / 3.0}, {30.1, 0.1, -0.0}, {35.0, std::numeric_limits<double>::denorm_min(), -2.0}},
        {{29.999999999999996, 1e-300, 3.141592653589793}, {30.0, 0.0, 0.0}, {33.3, 1.0 / 30.0, -1.0 / 7.0}}};
    const crplan::TrajectoryCsv csv(robot);
    std::string text = csv.header();
    for (std::size_t k = 0; k < shapes.size(); ++k)
        text += csv.row(0.1 * double(k), shapes[k], {"trajectory", "1-3"});
    crplan::test::TempDir dir;
    const auto reread = crplan::readTrajectoryFile(robot, dir.write("awkward.csv", text));
    ASSERT_EQ(reread.size(), shapes.size());
    for (std::size_t k = 0; k < shapes.size(); ++k)
        EXPECT_TRUE(sameBits(reread[k], shapes[k])) << text;
}

namespace
{
    /// `trajectory` of the path through the pipe's start, a bent middle section and back (issue 26).
    crplan::test::CliResult timed(const crplan::test::TempDir &dir, const std::vector<std::string> &limits)
    {
        const std::string path = pathFile(dir, straight + R"(, {"skp": [[30, 0, 0], [31, 0.01, 1.5708], [35, 0, 0]]}, )" +
                                                   straight);
        std::vector<std::string> args{"trajectory", path, "--scene", pipeScene, "-o", dir.file("traj.csv")};
        args.insert(args.end(), limits.begin(), limits.end());
        return runCrplan(args);
    }
} // namespace

TEST(CliTrajectory, SampleCountsOverTheBoundAreRefusedUpFront)
{
    // 1e12 samples a second, or a speed or acceleration so low that the path takes more than the
    // bound's samples: exit 2 naming the bound, not std::bad_alloc.
    crplan::test::TempDir dir;
    for (const std::vector<std::string> &limits :
         {std::vector<std::string>{"--rate", "1e6", "--max-actuator-speed", "1e-4"},
          {"--rate", "100", "--max-actuator-speed", "1e-6"},
          {"--rate", "100", "--max-actuator-speed", "2", "--max-actuator-accel", "1e-9"},
          {"--rate", "100", "--max-actuator-speed", "1e-300"}})
    {
        const auto r = timed(dir, limits);
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_NE(r.err.find("more than the 1000000 samples a trajectory may have"), std::string::npos) << r.err;
        EXPECT_TRUE(nothingAt(dir.file("traj.csv")));
    }
    for (const std::string rate : {"1e12", "1e-10", "5e-324", "0"})
    {
        const auto r = timed(dir, {"--rate", rate, "--max-actuator-speed", "2"});
        EXPECT_EQ(r.exitCode, 2) << r.describe();
        EXPECT_NE(r.err.find("--rate: must be between 0.001 and 1000000"), std::string::npos) << r.err;
    }
}

TEST(CliTrajectory, FastLimitsStillEndAtThePathsLastState)
{
    // Segments shorter than one period are one sample each, never none: the last sample is the
    // last state, whatever the speed or acceleration.
    crplan::test::TempDir dir;
    for (const std::vector<std::string> &limits :
         {std::vector<std::string>{"--rate", "100", "--max-actuator-speed", "1e12"},
          {"--rate", "0.001", "--max-actuator-speed", "2"},
          {"--rate", "100", "--max-actuator-speed", "1e308", "--max-actuator-accel", "1e308"}})
    {
        const auto r = timed(dir, limits);
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        const Csv csv = readCsv(dir.file("traj.csv"));
        // Three states, two moving segments of one sample each.
        ASSERT_EQ(csv.rows.size(), 3u) << limits[1] << " " << limits[3];
        EXPECT_EQ(csv.number(1, "kappa2"), 0.01);
        EXPECT_EQ(csv.number(2, "s2"), 30.0);
        EXPECT_EQ(csv.number(2, "kappa2"), 0.0);
    }
}

TEST(CliTrajectory, HugeAccelerationLimitsKeepTheSpeedLimit)
{
    // The cruise speed of the stretched trapezoid cancelled to noise for large a·T²: 954.9 cm/s
    // at a limit of 2 with 1e17 cm/s².
    crplan::test::TempDir dir;
    for (const std::string accel : {"1e11", "1e13", "1e17", "1e300"})
    {
        const auto r = timed(dir, {"--rate", "100", "--max-actuator-speed", "2", "--max-actuator-accel", accel});
        ASSERT_EQ(r.exitCode, 0) << r.describe();
        const auto [first, second] = actuatorDifferences(readCsv(dir.file("traj.csv")));
        EXPECT_LE(first, 2.0 / 100.0 * (1.0 + 1e-9) + 1e-12) << accel;
        EXPECT_GT(first, 0.9 * 2.0 / 100.0) << accel; // at the speed limit, not far below it
    }
}
