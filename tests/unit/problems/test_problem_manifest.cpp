// The manifest written and read back: the same set, every number exact; bad manifests rejected by
// file and key.
#include "Files.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/problems/ProblemManifest.hpp"

#include <gtest/gtest.h>

namespace
{
    crplan::ProblemManifest sample(const crplan::test::TempDir &dir)
    {
        crplan::ProblemManifest m;
        m.family = "opening";
        m.robot = "OctArm VI";
        m.robotFile = "octarm6";
        m.seed = 4294967295u;
        m.parameters = crplan::resolveParameters(crplan::familyEntry("opening"), {{"hole", "30.1"}});
        for (unsigned i = 0; i < 3; ++i)
        {
            const std::string name = "opening_00" + std::to_string(i);
            dir.write(name + ".yaml", "# a stand-in scene\n");
            m.problems.push_back({name, name + ".yaml", 1000u + i, {i != 1, "RRTConnect", 17u * i, 0.1 + 1e-17 * i}});
        }
        return m;
    }
} // namespace

TEST(ProblemManifest, RoundTrip)
{
    const crplan::test::TempDir dir;
    const crplan::ProblemManifest m = sample(dir);
    dir.write("manifest.yaml", crplan::manifestText(m));
    for (const std::string &path : {dir.file(""), dir.file("manifest.yaml")})
    {
        const crplan::ProblemManifest read = crplan::loadProblemManifest(path);
        EXPECT_EQ(read.family, m.family);
        EXPECT_EQ(read.robot, m.robot);
        EXPECT_EQ(read.robotFile, m.robotFile);
        EXPECT_EQ(read.seed, m.seed);
        EXPECT_EQ(read.parameters, m.parameters);
        EXPECT_EQ(read.parameters.at("hole"), 30.1);
        ASSERT_EQ(read.problems.size(), m.problems.size());
        for (std::size_t i = 0; i < m.problems.size(); ++i)
        {
            const auto &a = read.problems[i], &b = m.problems[i];
            EXPECT_EQ(a.name, b.name);
            EXPECT_EQ(a.scene, b.scene);
            EXPECT_EQ(a.seed, b.seed);
            EXPECT_EQ(a.feasibility.feasible, b.feasibility.feasible);
            EXPECT_EQ(a.feasibility.planner, b.feasibility.planner);
            EXPECT_EQ(a.feasibility.iterations, b.feasibility.iterations);
            EXPECT_EQ(a.feasibility.seconds, b.feasibility.seconds); // exact
            EXPECT_EQ(read.scenePath(i), dir.file(b.scene));
        }
        EXPECT_EQ(crplan::manifestText(read), crplan::manifestText(m));
    }
}

TEST(ProblemManifest, BadManifestsNameFileAndKey)
{
    const crplan::test::TempDir dir;
    const std::string good = crplan::manifestText(sample(dir));
    const auto fails = [&](const std::string &text, const std::string &expected)
    {
        dir.write("manifest.yaml", text);
        try
        {
            crplan::loadProblemManifest(dir.file("manifest.yaml"));
            ADD_FAILURE() << "no error, expected " << expected;
        }
        catch (const crplan::InputError &e)
        {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("manifest.yaml"), std::string::npos) << e.what();
        }
    };
    const auto replaced = [&](const std::string &from, const std::string &to)
    {
        std::string text = good;
        text.replace(text.find(from), from.size(), to);
        return text;
    };
    fails(replaced("family: opening", "family: tunnels"), "unknown problem family 'tunnels'");
    fails(replaced("hole: 30.1", "hole: 1000"), "--param hole=1000");
    fails(replaced("opening_001.yaml", "missing.yaml"), "missing.yaml");
    fails(replaced("name: \"opening_001\"", "name: \"opening_000\""), "repeats an earlier problem's name");
    fails(replaced("seed: 4294967295", "seed: -1"), "seed");
    fails(good + "extra: 1\n", "extra");
}
