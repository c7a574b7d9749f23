// The benchmark report page (crplan::benchmarkReport, written by `crplan benchmark --out DIR`) opened in
// headless Chromium: 28 planners' outcomes drawn without a script error, every planner and run counted.
#include "Browser.hpp"
#include "Files.hpp"
#include "PngImage.hpp"

#include "crplan/view/BenchmarkReport.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <string>
#include <vector>

using crplan::test::openInBrowser;

namespace
{
    /// As many planners as the largest benchmark (benchmarks/README.md), with solved, failed and
    /// crashed runs, spread times and two path measures; two planners that never solved, the first and
    /// one in the middle (Chart.js took a scatter's first point for the data's kind, then failed on the
    /// missing median after it: issue #25).
    std::vector<crplan::PlannerOutcome> outcomes(std::size_t planners, std::size_t runs)
    {
        std::vector<crplan::PlannerOutcome> all;
        for (std::size_t p = 0; p < planners; ++p)
        {
            crplan::PlannerOutcome o;
            o.planner = "Planner" + std::to_string(p);
            o.runs = runs;
            o.solved = p == 0 || p == 13 ? 0 : runs - 1 - p % 2;
            o.crashed = p % 2;
            std::vector<double> eta1, eta2;
            for (std::size_t r = 0; r < o.solved; ++r)
            {
                o.solveTimes.push_back(0.01 * double(p + 1) * double(r + 1));
                eta1.push_back(double(r) / double(runs));
                eta2.push_back(1.0 + double(p));
            }
            o.measures = {{"eta1", eta1}, {"eta2", eta2}};
            all.push_back(o);
        }
        return all;
    }
} // namespace

TEST(ReportBrowser, DrawsEveryPlannerWithoutErrors)
{
    const crplan::test::TempDir dir;
    const std::string page = dir.write("report.html", crplan::benchmarkReport(outcomes(28, 10), "bench: scene.yaml"));
    const std::string png = dir.file("report.png");
    const auto run = openInBrowser("file://" + page, 1200, 1400, png);
    EXPECT_EQ(run.result.exitCode, 0) << run.result.describe();
    EXPECT_EQ(run.elementText("crplan-errors"), "");
    for (const std::string &message : run.console())
        ADD_FAILURE() << "console message " << message;
    EXPECT_NE(run.dom.find("<title>bench: scene.yaml: 28 planners, 280 runs</title>"), std::string::npos);
    const std::string probe = run.elementText("crplan-probe");
    ASSERT_FALSE(probe.empty()) << "the page's script did not finish\n" << run.dom.substr(0, 2000);
    const nlohmann::json drawn = nlohmann::json::parse(probe);
    EXPECT_EQ(drawn["planners"], 28);
    EXPECT_EQ(drawn["runs"], 280);
    EXPECT_EQ(drawn["charts"], 4); // runs, times, eta1, eta2
    EXPECT_EQ(drawn["medians"], nlohmann::json::array({26, 26})); // every planner that solved, per measure
    // The solved runs' green bars (#2ca02c) are drawn.
    const crplan::test::PngImage image(png);
    std::size_t green = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
        {
            const auto pixel = image.at(x, y);
            green += std::abs(pixel.r - 0x2c) < 8 && std::abs(pixel.g - 0xa0) < 8 && std::abs(pixel.b - 0x2c) < 8;
        }
    EXPECT_GT(green, 1000u);
}

TEST(ReportBrowser, DrawsATableAndAChartPerFamily)
{
    const crplan::test::TempDir dir;
    std::vector<crplan::FamilyOutcome> families{{"pipes", 10, outcomes(4, 10)}, {"shelf", 10, outcomes(4, 10)}};
    const std::string page = dir.write("report.html", crplan::benchmarkReport(outcomes(4, 20), "suite: 20 problems", families));
    const auto run = openInBrowser("file://" + page, 1200, 1400, dir.file("report.png"));
    EXPECT_EQ(run.result.exitCode, 0) << run.result.describe();
    EXPECT_EQ(run.elementText("crplan-errors"), "");
    for (const std::string &message : run.console())
        ADD_FAILURE() << "console message " << message;
    const std::string probe = run.elementText("crplan-probe");
    ASSERT_FALSE(probe.empty()) << "the page's script did not finish\n" << run.dom.substr(0, 2000);
    const nlohmann::json drawn = nlohmann::json::parse(probe);
    EXPECT_EQ(drawn["families"], (nlohmann::json{"pipes", "shelf"}));
    EXPECT_EQ(drawn["charts"], 6); // runs, times, eta1, eta2 and one per family
    // Each family's table: a header and a row per planner, Planner1 solving 8 of 10 (80 %).
    EXPECT_NE(run.dom.find("Family pipes (10 problems)"), std::string::npos);
    EXPECT_NE(run.dom.find("Family shelf (10 problems)"), std::string::npos);
    EXPECT_NE(run.dom.find("<td>Planner1</td><td>8/10</td><td>80 %</td>"), std::string::npos) << run.dom.substr(0, 4000);
}
