// The `crplan fk`, `ik` and `bench` subcommands, run as a subprocess: the documented JSON shape and
// values, and on bad input a non-zero exit, a message on stderr and nothing on stdout.
#include "CliRunner.hpp"

#include "crplan/core/JonesLimits.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>

namespace crplan
{
    namespace
    {
        using nlohmann::json;

        const std::string robotFile = bundledFile("robots/octarm6.yaml");
        const std::string startSkp = "30 0 0; 30 0 0; 35 0 0"; // docs/experiment.md start configuration
        const std::string startXyz = "0 0 30; 0 0 66; 0 0 107";

        /// Runs a subcommand that must succeed with --json, and parses its output.
        json runJson(const std::vector<std::string> &arguments)
        {
            std::vector<std::string> withJson = arguments;
            withJson.push_back("--json");
            const test::CliResult r = test::runCrplan(withJson);
            EXPECT_EQ(r.exitCode, 0) << r.describe();
            EXPECT_EQ(r.err, "") << r.describe();
            return json::parse(r.out);
        }

        /// The documented per-section fields, with their types.
        void expectSectionShape(const json &section)
        {
            for (const char *number : {"s", "kappa", "phi", "kappa_max"})
                EXPECT_TRUE(section.at(number).is_number()) << number;
            for (const char *triple : {"endpoint", "actuator_lengths"})
            {
                ASSERT_TRUE(section.at(triple).is_array()) << triple;
                ASSERT_EQ(section.at(triple).size(), 3u) << triple;
                for (const json &v : section.at(triple))
                    EXPECT_TRUE(v.is_number()) << triple;
            }
            EXPECT_TRUE(section.at("within_limits").is_boolean());
            EXPECT_TRUE(section.at("limits").is_string());
        }

        /// "x y z; x y z; …" from the JSON end-points, at full precision.
        std::string endpointRows(const json &output)
        {
            std::string rows;
            for (const json &section : output.at("sections"))
            {
                char row[128];
                const json &p = section.at("endpoint");
                std::snprintf(row, sizeof row, "%.17g %.17g %.17g; ", p[0].get<double>(), p[1].get<double>(),
                              p[2].get<double>());
                rows += row;
            }
            return rows;
        }

        /// The command must fail cleanly: non-zero exit, nothing on stdout, a message on stderr
        /// containing every one of `mentions`.
        void expectCleanFailure(const std::vector<std::string> &arguments, const std::vector<std::string> &mentions)
        {
            const test::CliResult r = test::runCrplan(arguments);
            EXPECT_NE(r.exitCode, 0) << r.describe();
            EXPECT_FALSE(r.signaled) << r.describe();
            EXPECT_EQ(r.out, "") << r.describe();
            EXPECT_NE(r.err, "") << r.describe();
            for (const std::string &part : mentions)
                EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' not in stderr\n" << r.describe();
        }
    } // namespace

    TEST(CliKinematics, FkJsonOfTheStartConfiguration)
    {
        const json out = runJson({"fk", "--robot", robotFile, "--skp", startSkp});
        const Robot robot = loadRobot(robotFile);
        ASSERT_EQ(out.at("sections").size(), 3u);
        const double s[] = {30, 30, 35}, z[] = {30, 66, 107};
        for (std::size_t i = 0; i < 3; ++i)
        {
            const json &section = out["sections"][i];
            expectSectionShape(section);
            EXPECT_EQ(section["s"], s[i]);
            EXPECT_EQ(section["kappa"], 0.0);
            EXPECT_EQ(section["endpoint"], json::array({0.0, 0.0, z[i]}));
            EXPECT_EQ(section["actuator_lengths"], json::array({s[i], s[i], s[i]})); // straight: all = s
            EXPECT_DOUBLE_EQ(section["kappa_max"].get<double>(), JonesLimits(robot.section(i)).kappaMax(s[i], 0.0));
            EXPECT_EQ(section["within_limits"], true);
        }
    }

    TEST(CliKinematics, IkJsonOfTheStartConfiguration)
    {
        const json out = runJson({"ik", "--robot", robotFile, "--xyz", startXyz});
        ASSERT_EQ(out.at("sections").size(), 3u);
        const double s[] = {30, 30, 35}, z[] = {30, 66, 107};
        for (std::size_t i = 0; i < 3; ++i)
        {
            const json &section = out["sections"][i];
            expectSectionShape(section);
            EXPECT_EQ(section["s"], s[i]);
            EXPECT_EQ(section["kappa"], 0.0);
            EXPECT_EQ(section["endpoint"], json::array({0.0, 0.0, z[i]}));
            EXPECT_EQ(section["within_limits"], true);
        }
    }

    TEST(CliKinematics, FkThenIkOnThePrintedEndpointsReproducesTheShape)
    {
        const json fk = runJson({"fk", "--robot", robotFile, "--skp", "35 0.03 0.5; 33 0.05 -1.2; 40 0.04 2.5"});
        const json ik = runJson({"ik", "--robot", robotFile, "--xyz", endpointRows(fk)});
        for (std::size_t i = 0; i < 3; ++i)
        {
            const json &a = fk["sections"][i], &b = ik["sections"][i];
            for (const char *key : {"s", "kappa", "phi", "kappa_max"})
                EXPECT_NEAR(a[key].get<double>(), b[key].get<double>(), 1e-9) << key << " of section " << i;
            for (int k = 0; k < 3; ++k)
            {
                EXPECT_NEAR(a["endpoint"][k].get<double>(), b["endpoint"][k].get<double>(), 1e-9);
                EXPECT_NEAR(a["actuator_lengths"][k].get<double>(), b["actuator_lengths"][k].get<double>(), 1e-9);
            }
            EXPECT_EQ(a["within_limits"], b["within_limits"]);
        }
    }

    TEST(CliKinematics, LimitViolationsAreReportedNotRejected)
    {
        // fk reports a shape outside the limits (section 2 too short, section 3 too bent).
        const json out = runJson({"fk", "--robot", robotFile, "--skp", "30 0 0; 20 0 0; 40 0.5 0"});
        EXPECT_EQ(out["sections"][0]["within_limits"], true);
        EXPECT_EQ(out["sections"][1]["within_limits"], false);
        EXPECT_NE(out["sections"][1]["limits"].get<std::string>().find("below l_min"), std::string::npos);
        EXPECT_EQ(out["sections"][2]["within_limits"], false);
        EXPECT_NE(out["sections"][2]["limits"].get<std::string>().find("kappa_max"), std::string::npos);
    }

    TEST(CliKinematics, TextOutputIsATable)
    {
        const test::CliResult r = test::runCrplan({"fk", "--robot", robotFile, "--skp", startSkp});
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        EXPECT_NE(r.out.find("OctArm VI"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("within limits"), std::string::npos) << r.out;
        EXPECT_EQ(r.err, "");
    }

    TEST(CliKinematics, BadInputFailsCleanly)
    {
        const test::TempDir dir;
        const std::string badRobot =
            dir.write("bad.yaml", "sections:\n  - {l_min: 28, l_max: 42, d: x, dead_length: 6, radius: 4.5}\n");
        const std::string missing = dir.file("missing.yaml");
        expectCleanFailure({"fk", "--robot", robotFile, "--skp", "30 x 0; 30 0 0; 35 0 0"}, {"--skp", "'x'", "row 1"});
        expectCleanFailure({"fk", "--robot", robotFile, "--skp", "30 0 0; 30 0 0; 35 0 nan"}, {"'nan'", "finite"});
        expectCleanFailure({"fk", "--robot", robotFile, "--skp", "30 0 0; 30 0; 35 0 0"}, {"row 2", "expected 3"});
        expectCleanFailure({"fk", "--robot", robotFile, "--skp", "30 0 0; 30 0 0"}, {"2 rows", "3 sections"});
        expectCleanFailure({"fk", "--robot", robotFile, "--skp", " ; "}, {"no rows"});
        expectCleanFailure({"ik", "--robot", robotFile, "--xyz", startXyz + "; 0 0 150"}, {"4 rows"});
        expectCleanFailure({"fk", "--robot", robotFile, "--skp", "30 -0.01 0; 30 0 0; 35 0 0"}, {"row 1", "kappa"});
        expectCleanFailure({"fk", "--robot", robotFile, "--skp", "30 0 0; -5 0 0; 35 0 0"}, {"row 2", "s must be > 0"});
        // s·kappa, or the stacked coordinates, beyond double's range: was a null end-point, exit 0.
        expectCleanFailure({"fk", "--robot", robotFile, "--skp", "1e308 1e308 0; 30 0 0; 35 0 0", "--json"},
                           {"--skp: row 1", "not finite"});
        expectCleanFailure({"fk", "--robot", robotFile, "--skp", "1e308 0 0; 1e308 0 0; 35 0 0"},
                           {"--skp: row 2", "not finite"});
        expectCleanFailure({"ik", "--robot", robotFile, "--xyz", "0 0 0; 0 0 66; 0 0 107"}, {"section 1", "base"});
        expectCleanFailure({"ik", "--robot", robotFile, "--xyz", "0 0 30; 0 0 66; 0 0 60"}, {"section 3", "negative"});
        expectCleanFailure({"fk", "--robot", missing, "--skp", startSkp}, {"missing.yaml"});
        expectCleanFailure({"fk", "--robot", badRobot, "--skp", "30 0 0"}, {"bad.yaml", "sections[0].d", "'x'"});
        expectCleanFailure({"fk", "--robot", robotFile}, {"--skp"});
        expectCleanFailure({}, {});
    }

    TEST(CliKinematicsBench, ReportsPerSectionTimes)
    {
        const json out =
            runJson({"perf", "--kind", "ik", "--sections", "6", "--batch", "200", "--repeats", "3", "--seed", "4"});
        EXPECT_EQ(out.at("kind"), "ik");
        EXPECT_EQ(out.at("sections"), 6);
        const double perCall = out.at("median_ns_per_call").get<double>();
        EXPECT_GT(perCall, 0.0);
        EXPECT_DOUBLE_EQ(out.at("median_ns_per_section").get<double>(), perCall / 6);
        expectCleanFailure({"perf", "--kind", "warp"}, {"--kind"});
    }
} // namespace crplan
