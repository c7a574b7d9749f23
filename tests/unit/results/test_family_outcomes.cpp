// A problem-set benchmark's results per family (src/results/PlannerOutcomes.cpp) from a small known
// experiment: which runs each family holds, what each planner solved there, and the markdown tables.
#include "crplan/results/PlannerOutcomes.hpp"

#include <gtest/gtest.h>

#include <ompl/base/PlannerStatus.h>

using crplan::familyOutcomes;
using crplan::familySummary;

namespace
{
    ompl::tools::Benchmark::RunProperties run(const std::string &family, const std::string &problem, bool solved,
                                              double time, double eta1 = 0.0)
    {
        ompl::tools::Benchmark::RunProperties p{{"family TEXT", family},
                                                {"problem TEXT", problem},
                                                {"solved BOOLEAN", solved ? "1" : "0"},
                                                {"time REAL", std::to_string(time)},
                                                {"status ENUM", std::to_string(int(ompl::base::PlannerStatus::EXACT_SOLUTION))}};
        if (solved)
            p["eta1 REAL"] = std::to_string(eta1);
        return p;
    }

    /// Two planners on two families: pipes (problems p0, p1) and shelf (s0); one crashed run.
    ompl::tools::Benchmark::CompleteExperiment experiment()
    {
        ompl::tools::Benchmark::CompleteExperiment e;
        ompl::tools::Benchmark::PlannerExperiment a, b;
        a.name = "geometric_A";
        a.runs = {run("pipes", "p0", true, 0.1, 10), run("pipes", "p1", true, 0.3, 30), run("shelf", "s0", false, 1.0)};
        b.name = "geometric_B";
        b.runs = {run("pipes", "p0", false, 1.0), run("pipes", "p1", true, 0.5, 50), run("shelf", "s0", true, 0.2, 20)};
        b.runs[0]["status ENUM"] = std::to_string(int(ompl::base::PlannerStatus::CRASH));
        e.planners = {a, b};
        return e;
    }
} // namespace

TEST(FamilyOutcomes, EachFamilyCountsItsOwnRuns)
{
    const auto families = familyOutcomes(experiment());
    ASSERT_EQ(families.size(), 2u);
    EXPECT_EQ(families[0].family, "pipes");
    EXPECT_EQ(families[0].problems, 2u);
    EXPECT_EQ(families[1].family, "shelf");
    EXPECT_EQ(families[1].problems, 1u);
    const auto &pipesA = families[0].planners[0], &pipesB = families[0].planners[1];
    EXPECT_EQ(pipesA.planner, "A");
    EXPECT_EQ(pipesA.runs, 2u);
    EXPECT_EQ(pipesA.solved, 2u);
    EXPECT_EQ(pipesA.solveTimes, (std::vector<double>{0.1, 0.3}));
    EXPECT_EQ(pipesB.runs, 2u);
    EXPECT_EQ(pipesB.solved, 1u);
    EXPECT_EQ(pipesB.crashed, 1u);
    const auto &shelfA = families[1].planners[0], &shelfB = families[1].planners[1];
    EXPECT_EQ(shelfA.solved, 0u);
    EXPECT_EQ(shelfB.solved, 1u);
    EXPECT_EQ(shelfB.solveTimes, (std::vector<double>{0.2}));
    // Every run belongs to exactly one family.
    for (std::size_t p = 0; p < 2; ++p)
        EXPECT_EQ(families[0].planners[p].runs + families[1].planners[p].runs, 3u);
}

TEST(FamilyOutcomes, MarkdownTablesHoldTheMedians)
{
    const std::string md = familySummary(familyOutcomes(experiment()), "bench");
    EXPECT_NE(md.find("## pipes (2 problems)"), std::string::npos) << md;
    EXPECT_NE(md.find("| A | 2/2 | 100 % | 0.200 | 20.0 | – |"), std::string::npos) << md; // median of 0.1, 0.3
    EXPECT_NE(md.find("| B | 1/2 | 50 % | 0.500 | 50.0 | – |"), std::string::npos) << md;
    EXPECT_NE(md.find("## shelf (1 problems)"), std::string::npos) << md;
    EXPECT_NE(md.find("| A | 0/1 | 0 % | – | – | – |"), std::string::npos) << md;
    EXPECT_NE(md.find("| B | 1/1 | 100 % | 0.200 | 20.0 | – |"), std::string::npos) << md;
}

TEST(FamilyOutcomes, OneSceneBenchmarkHasNoFamilies)
{
    auto e = experiment();
    for (auto &planner : e.planners)
        for (auto &r : planner.runs)
        {
            r.erase("family TEXT");
            r.erase("problem TEXT");
        }
    EXPECT_TRUE(familyOutcomes(e).empty());
}
