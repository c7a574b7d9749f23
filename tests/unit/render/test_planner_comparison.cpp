// The planner comparison picture (Charts.hpp, detail/PlannerComparisonLayout.hpp) measured on its PNG:
// a row per planner whose names never overlap at 28 planners, success bars as long as the solved
// share, crashes in the crash colour, solve times on a log axis of decades.
#include "Files.hpp"
#include "PngImage.hpp"

#include "crplan/render/Charts.hpp"
#include "crplan/render/detail/PlannerComparisonLayout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using crplan::detail::PlannerComparisonLayout;
using crplan::PlannerOutcome;
using crplan::test::PngImage;
using crplan::test::Rgb;

namespace
{
    /// The 28 planners of benchmarks/ompl_pipe_all.yaml with made-up outcomes: every solved share,
    /// some crashes, times over four decades, six measures.
    std::vector<PlannerOutcome> allPlanners()
    {
        const std::vector<std::string> names{"greedy_potential",
                                             "best_first_potential",
                                             "RRT",
                                             "RRTConnect",
                                             "RRTstar",
                                             "InformedRRTstar",
                                             "RRTXstatic",
                                             "LazyRRT",
                                             "BiTRRT",
                                             "TRRT",
                                             "PRM",
                                             "PRMstar",
                                             "LazyPRM",
                                             "LazyPRMstar",
                                             "KPIECE1",
                                             "BKPIECE1",
                                             "LBKPIECE1",
                                             "EST",
                                             "BiEST",
                                             "ProjEST",
                                             "SBL",
                                             "STRIDE",
                                             "PDST",
                                             "FMT",
                                             "BFMT",
                                             "SST",
                                             "BITstar",
                                             "ABITstar"};
        std::vector<PlannerOutcome> outcomes;
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            PlannerOutcome o{names[i], 10, i % 11, i % 3 == 0 ? (10 - i % 11) / 2 : 0, {}, {}};
            for (std::size_t run = 0; run < o.solved; ++run)
                o.solveTimes.push_back(0.002 * std::pow(10.0, 0.4 * double((i + run) % 10)));
            for (int k = 1; k <= 6; ++k)
            {
                std::vector<double> values;
                for (std::size_t run = 0; run < o.solved; ++run)
                    values.push_back(10.0 * k + double(i) + 0.7 * double(run));
                o.measures.push_back({"eta" + std::to_string(k), values});
            }
            outcomes.push_back(o);
        }
        return outcomes;
    }

    /// Draws the outcomes to a PNG and hands its pixels and the layout to `check`.
    void inspect(const std::vector<PlannerOutcome> &outcomes,
                 const std::function<void(const PngImage &, const PlannerComparisonLayout &)> &check)
    {
        const crplan::test::TempDir dir;
        const std::string png = dir.file("comparison.png");
        crplan::drawPlannerComparison(outcomes, "comparison", png);
        const PngImage image(png);
        const PlannerComparisonLayout layout = crplan::detail::plannerComparisonLayout(outcomes);
        ASSERT_EQ(image.width(), layout.width());
        ASSERT_EQ(image.height(), layout.height());
        check(image, layout);
    }

    bool isInk(const Rgb &p)
    {
        return p.r < 128 && p.g < 128 && p.b < 128;
    }
    bool isSolveTimeDot(const Rgb &p)
    {
        return p.b - p.r > 50;
    }
    bool isGridLine(const Rgb &p)
    {
        return p.r == p.g && p.g == p.b && p.r > 150 && p.r < 240;
    }

    bool near(const Rgb &p, const crplan::drawing::Colour &c)
    {
        return crplan::test::near(p, c.r, c.g, c.b);
    }

    /// Pixels along picture row y from x0 to x1 that match.
    std::vector<int> matching(const PngImage &image, double y, double x0, double x1,
                              const std::function<bool(const Rgb &)> &match)
    {
        std::vector<int> xs;
        for (int x = int(x0); x < int(x1); ++x)
            if (match(image.at(x, y)))
                xs.push_back(x);
        return xs;
    }

    /// Centres of the groups of sorted pixel columns (a gap of more than `gap` starts a new group).
    std::vector<double> groupCentres(const std::vector<int> &xs, int gap)
    {
        std::vector<double> centres;
        for (std::size_t begin = 0, i = 0; i < xs.size(); ++i)
            if (i + 1 == xs.size() || xs[i + 1] - xs[i] > gap)
            {
                centres.push_back(0.5 * (xs[begin] + xs[i] + 1)); // pixel x covers [x, x + 1)
                begin = i + 1;
            }
        return centres;
    }

    struct Band
    {
        int top, bottom; ///< rows of ink, inclusive
    };

    /// Vertical runs of picture rows, from y0 to y1, with ink between x0 and x1.
    std::vector<Band> inkBands(const PngImage &image, double x0, double x1, double y0, double y1)
    {
        std::vector<Band> bands;
        bool inside = false;
        for (int y = int(y0); y < int(y1); ++y)
        {
            const bool ink = !matching(image, y, x0, x1, isInk).empty();
            if (ink && !inside)
                bands.push_back({y, y});
            if (ink)
                bands.back().bottom = y;
            inside = ink;
        }
        return bands;
    }
} // namespace

TEST(PlannerComparison, TwentyEightNamesEachKeepARowOfTheirOwn)
{
    const auto outcomes = allPlanners();
    ASSERT_EQ(outcomes.size(), 28u);
    EXPECT_GT(crplan::plannerComparisonHeight(28), crplan::plannerComparisonHeight(3));
    inspect(
        outcomes,
        [&](const PngImage &image, const PlannerComparisonLayout &layout)
        {
            EXPECT_EQ(image.height(), crplan::plannerComparisonHeight(28));
            // Every name is ink between the picture's left edge and the bar, in its own band of rows.
            const auto bands = inkBands(image, 0, layout.bar().left, layout.rowTop(0), layout.rowTop(28));
            ASSERT_EQ(bands.size(), 28u);
            for (std::size_t row = 0; row < bands.size(); ++row)
            {
                EXPECT_GE(bands[row].top, layout.rowTop(row)) << outcomes[row].planner;
                EXPECT_LT(bands[row].bottom, layout.rowTop(row + 1)) << outcomes[row].planner;
                EXPECT_GE(bands[row].bottom - bands[row].top + 1, 8)
                    << outcomes[row].planner << " is too small to read";
            }
            // And no name runs into the bar column.
            for (std::size_t row = 0; row < 28; ++row)
                EXPECT_TRUE(
                    matching(image, layout.rowCentre(row), layout.names().right(), layout.bar().left, isInk).empty());
        });
}

TEST(PlannerComparison, SuccessBarIsAsLongAsTheSolvedShare)
{
    std::vector<PlannerOutcome> outcomes;
    for (std::size_t solved = 0; solved <= 10; ++solved)
        outcomes.push_back({"P" + std::to_string(solved), 10, solved, 0, std::vector<double>(solved, 0.1), {}});
    outcomes.push_back({"seven runs", 7, 3, 0, {0.1, 0.2, 0.3}, {}});
    inspect(outcomes,
            [&](const PngImage &image, const PlannerComparisonLayout &layout)
            {
                const auto &bar = layout.bar();
                for (std::size_t row = 0; row < outcomes.size(); ++row)
                {
                    const double share = double(outcomes[row].solved) / double(outcomes[row].runs);
                    const auto green = matching(image, layout.rowCentre(row), bar.left, bar.right(),
                                                [](const Rgb &p) { return near(p, crplan::detail::solvedRunColour); });
                    const auto grey = matching(image, layout.rowCentre(row), bar.left, bar.right(),
                                               [](const Rgb &p) { return near(p, crplan::detail::unsolvedRunColour); });
                    EXPECT_NEAR(double(green.size()), share * bar.width, 1.5) << outcomes[row].planner;
                    EXPECT_NEAR(double(grey.size()), (1.0 - share) * bar.width, 1.5) << outcomes[row].planner;
                }
            });
}

TEST(PlannerComparison, CrashesShowInTheCrashColourAfterTheSolvedRuns)
{
    const std::vector<PlannerOutcome> outcomes{{"crashing", 10, 4, 3, {0.1, 0.1, 0.2, 0.3}, {}},
                                               {"steady", 10, 4, 0, {0.1, 0.1, 0.2, 0.3}, {}}};
    inspect(outcomes,
            [&](const PngImage &image, const PlannerComparisonLayout &layout)
            {
                const auto red = [](const Rgb &p) { return near(p, crplan::detail::crashedRunColour); };
                const auto &bar = layout.bar();
                const auto crashed = matching(image, layout.rowCentre(0), bar.left, bar.right(), red);
                ASSERT_FALSE(crashed.empty());
                EXPECT_NEAR(double(crashed.size()), 0.3 * bar.width, 1.5);
                EXPECT_NEAR(crashed.front(), bar.at(0.4), 1.0);
                EXPECT_TRUE(matching(image, layout.rowCentre(1), bar.left, bar.right(), red).empty());
                // The count says so in the same colour: ", 3 crashed" after "4/10".
                const auto &counts = layout.counts();
                const auto redText = [](const Rgb &p) { return p.r > 150 && p.g < 110 && p.b < 110; };
                const auto anyRedText = [&](std::size_t row)
                {
                    for (double y = layout.rowTop(row); y < layout.rowTop(row + 1); ++y)
                        if (!matching(image, y, counts.left, counts.right(), redText).empty())
                            return true;
                    return false;
                };
                EXPECT_TRUE(anyRedText(0));
                EXPECT_FALSE(anyRedText(1));
            });
}

TEST(PlannerComparison, SolveTimesLieOnALogAxisOfDecades)
{
    const std::vector<PlannerOutcome> outcomes{
        {"ends", 2, 2, 0, {0.01, 1.0}, {}}, {"middle", 1, 1, 0, {0.1}, {}}, {"none", 1, 0, 0, {}, {}}};
    inspect(outcomes,
            [&](const PngImage &image, const PlannerComparisonLayout &layout)
            {
                EXPECT_EQ(layout.firstDecade(), -2);
                EXPECT_EQ(layout.lastDecade(), 0);
                const auto &times = layout.times();
                const auto dots = [&](std::size_t row)
                {
                    // A gap of a few pixels is the median's bar across a dot.
                    return groupCentres(
                        matching(image, layout.rowCentre(row), times.left, times.right(), isSolveTimeDot), 6);
                };
                const auto ends = dots(0), middle = dots(1);
                ASSERT_EQ(ends.size(), 2u);
                ASSERT_EQ(middle.size(), 1u);
                EXPECT_TRUE(dots(2).empty());
                // The grid lines of 10 ms, 100 ms and 1 s, above the dots in the first row.
                // (Two pixels in from the frame, whose antialiased edge is grey too.)
                const double y = layout.rowTop(0) + 2;
                const auto grid = groupCentres(matching(image, y, times.left + 2, times.right() - 2, isGridLine), 1);
                ASSERT_EQ(grid.size(), 3u);
                const double decade = grid[1] - grid[0];
                EXPECT_NEAR(grid[2] - grid[1], decade, 1.0);
                EXPECT_GT(decade, 50.0);
                // 0.01 s and 1 s two decades apart, 0.1 s halfway (a linear axis would put it at 9 %).
                EXPECT_NEAR(ends[1] - ends[0], 2.0 * decade, 1.5);
                EXPECT_NEAR(ends[0], grid[0], 1.5);
                EXPECT_NEAR(middle[0], grid[1], 1.5);
                EXPECT_NEAR(ends[1], grid[2], 1.5);
            });
}

TEST(PlannerComparison, DecadesAreLabelledInWholeUnits)
{
    EXPECT_EQ(crplan::detail::decadeLabel(-6), "1 µs");
    EXPECT_EQ(crplan::detail::decadeLabel(-4), "100 µs");
    EXPECT_EQ(crplan::detail::decadeLabel(-3), "1 ms");
    EXPECT_EQ(crplan::detail::decadeLabel(-2), "10 ms");
    EXPECT_EQ(crplan::detail::decadeLabel(-1), "100 ms");
    EXPECT_EQ(crplan::detail::decadeLabel(0), "1 s");
    EXPECT_EQ(crplan::detail::decadeLabel(2), "100 s");
}

TEST(PlannerComparison, TimeAxisSpansTheFewestDecadesHoldingEveryTime)
{
    const auto decades = [](std::vector<double> times)
    {
        const auto layout = crplan::detail::plannerComparisonLayout({{"p", times.size(), times.size(), 0, times, {}}});
        return std::make_pair(layout.firstDecade(), layout.lastDecade());
    };
    EXPECT_EQ(decades({0.003, 0.4}), std::make_pair(-3, 0));
    EXPECT_EQ(decades({0.2}), std::make_pair(-1, 0));
    EXPECT_EQ(decades({1.0}), std::make_pair(0, 1));
    EXPECT_EQ(decades({0.0, 2.5}), std::make_pair(-6, 1)); // 0 s is drawn at 1 µs
    EXPECT_EQ(decades({}), std::make_pair(-2, 0));
}
