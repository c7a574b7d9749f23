// Reading robots from YAML (docs/kinematics.md §1): the bundled OctArm VI, and an InputError naming the file
// and the field for every kind of bad input.
#include "Files.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace crplan
{
    namespace
    {
        /// The bundled robot's sections with one line replaced, for the per-field bad cases.
        std::string octArmWith(int section, const std::string &line)
        {
            std::string lines[3] = {"  - {l_min: 28.0, l_max: 42.0, d: 3.0, dead_length: 6.0, radius: 4.5}\n",
                                    "  - {l_min: 26.5, l_max: 44.0, d: 3.0, dead_length: 6.0, radius: 4.5}\n",
                                    "  - {l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4.0, radius: 4.5}\n"};
            lines[section] = "  - " + line + "\n";
            return "name: bad\nsections:\n" + lines[0] + lines[1] + lines[2];
        }

        struct BadRobot
        {
            const char *what;
            std::string yaml;
            std::vector<std::string> mentions; ///< substrings the message must contain
        };

        std::vector<BadRobot> badRobots()
        {
            return {
                {"YAML syntax error", "name: x\nsections: [ {l_min: 1\n", {"YAML syntax error", "line"}},
                {"empty document", "", {"expected a mapping"}},
                {"unknown top-level key", "name: x\ncolour: red\nsections: []\n", {"unknown key 'colour'"}},
                {"unknown key in a section",
                 octArmWith(1, "{l_min: 26.5, l_max: 44.0, d: 3.0, dead_length: 6.0, radius: 4.5, dd: 3}"),
                 {"sections[1]", "unknown key 'dd'"}},
                {"missing sections", "name: x\n", {"sections", "expected a sequence", "missing"}},
                {"non-scalar key", "? [a, b]\n: 1\nsections: []\n", {"keys must be plain names"}},
                {"missing field",
                 octArmWith(1, "{l_min: 26.5, l_max: 44.0, dead_length: 6.0, radius: 4.5}"),
                 {"sections[1].d", "missing"}},
                {"string for a number",
                 octArmWith(1, "{l_min: 26.5, l_max: 44.0, d: three, dead_length: 6.0, radius: 4.5}"),
                 {"sections[1].d", "expected a number", "'three'"}},
                {"number with trailing text",
                 octArmWith(0, "{l_min: 28cm, l_max: 42.0, d: 3.0, dead_length: 6.0, radius: 4.5}"),
                 {"sections[0].l_min", "'28cm'"}},
                {"list for a number",
                 octArmWith(2, "{l_min: 32.5, l_max: [53.5], d: 1.7321, dead_length: 4.0, radius: 4.5}"),
                 {"sections[2].l_max", "a sequence"}},
                {"mapping for the sections list",
                 "name: x\nsections: {l_min: 1}\n",
                 {"sections", "expected a sequence", "a mapping"}},
                {"scalar for a section", "name: x\nsections: [3]\n", {"sections[0]", "expected a mapping"}},
                {"mapping for the name",
                 "name: {first: x}\nsections:\n  - {l_min: 1, l_max: 2, d: 1, dead_length: 0, radius: 1}\n",
                 {"name", "expected a string"}},
                {"NaN",
                 octArmWith(1, "{l_min: 26.5, l_max: 44.0, d: .nan, dead_length: 6.0, radius: 4.5}"),
                 {"sections[1].d", "NaN"}},
                {"infinity",
                 octArmWith(0, "{l_min: 28.0, l_max: .inf, d: 3.0, dead_length: 6.0, radius: 4.5}"),
                 {"sections[0].l_max", "finite"}},
                {"negative infinity",
                 octArmWith(2, "{l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: -.inf, radius: 4.5}"),
                 {"sections[2].dead_length", "finite"}},
                {"zero d",
                 octArmWith(1, "{l_min: 26.5, l_max: 44.0, d: 0, dead_length: 6.0, radius: 4.5}"),
                 {"sections[1].d", "> 0", "'0'"}},
                {"negative l_min",
                 octArmWith(0, "{l_min: -28.0, l_max: 42.0, d: 3.0, dead_length: 6.0, radius: 4.5}"),
                 {"sections[0].l_min", "> 0"}},
                {"zero radius",
                 octArmWith(2, "{l_min: 32.5, l_max: 53.5, d: 1.7321, dead_length: 4.0, radius: 0.0}"),
                 {"sections[2].radius", "> 0"}},
                {"negative dead length",
                 octArmWith(1, "{l_min: 26.5, l_max: 44.0, d: 3.0, dead_length: -1, radius: 4.5}"),
                 {"sections[1].dead_length", ">= 0", "'-1'"}},
                {"l_min equal to l_max",
                 octArmWith(1, "{l_min: 44.0, l_max: 44.0, d: 3.0, dead_length: 6.0, radius: 4.5}"),
                 {"sections[1].l_max", "must exceed l_min"}},
                {"l_min above l_max",
                 octArmWith(2, "{l_min: 53.5, l_max: 32.5, d: 1.7321, dead_length: 4.0, radius: 4.5}"),
                 {"sections[2].l_max", "must exceed l_min", "'32.5'"}},
                {"empty sections list", "name: x\nsections: []\n", {"sections", "at least one section"}},
            };
        }

        std::string messageOf(const std::string &path)
        {
            try
            {
                loadRobot(path);
            }
            catch (const InputError &e)
            {
                return e.what();
            }
            catch (const std::exception &e)
            {
                return std::string("not an InputError: ") + e.what();
            }
            return "no error";
        }
    } // namespace

    TEST(RobotLoader, BundledOctArmHasTheSpecsValues)
    {
        const Robot robot = loadRobot(bundledFile("robots/octarm6.yaml"));
        EXPECT_EQ(robot.name(), "OctArm VI");
        ASSERT_EQ(robot.size(), 3u);
        // docs/kinematics.md §1 table: l_min, l_max, d, dead_length; the thesis' 4.5 cm body radius.
        const double expected[3][4] = {{28.0, 42.0, 3.0, 6.0}, {26.5, 44.0, 3.0, 6.0}, {32.5, 53.5, 1.7321, 4.0}};
        for (std::size_t i = 0; i < 3; ++i)
        {
            const SectionParams &p = robot.section(i);
            EXPECT_EQ(p.lMin, expected[i][0]) << "section " << i;
            EXPECT_EQ(p.lMax, expected[i][1]) << "section " << i;
            EXPECT_EQ(p.d, expected[i][2]) << "section " << i;
            EXPECT_EQ(p.deadLength, expected[i][3]) << "section " << i;
            EXPECT_EQ(p.radius, 4.5) << "section " << i;
        }
        EXPECT_TRUE(robot.basePose().isIdentity());
        EXPECT_DOUBLE_EQ(robot.reach(), 42.0 + 6.0 + 44.0 + 6.0 + 53.5 + 4.0);
    }

    TEST(RobotLoader, NameIsOptional)
    {
        const test::TempDir dir;
        const std::string path =
            dir.write("anonymous.yaml", "sections:\n  - {l_min: 1, l_max: 2, d: 0.5, dead_length: 0, radius: 1}\n");
        const Robot robot = loadRobot(path);
        EXPECT_EQ(robot.name(), "robot");
        EXPECT_EQ(robot.size(), 1u);
        EXPECT_EQ(robot.section(0).deadLength, 0.0);
    }

    TEST(RobotLoader, MissingFileNamesTheFile)
    {
        const test::TempDir dir;
        const std::string path = dir.file("no-such-robot.yaml");
        const std::string message = messageOf(path);
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find("cannot read"), std::string::npos) << message;
    }

    TEST(RobotLoader, EveryBadInputNamesTheFileAndTheField)
    {
        const test::TempDir dir;
        int n = 0;
        for (const BadRobot &bad : badRobots())
        {
            const std::string path = dir.write("bad" + std::to_string(n++) + ".yaml", bad.yaml);
            const std::string message = messageOf(path);
            EXPECT_EQ(message.rfind(path + ":", 0), 0u) << bad.what << ": " << message;
            for (const std::string &part : bad.mentions)
                EXPECT_NE(message.find(part), std::string::npos) << bad.what << ": '" << part << "' not in " << message;
        }
    }
} // namespace crplan
