// Result pictures (Charts.hpp): file formats and sizes, markers where the projection puts them,
// bad input rejected with nothing written.
#include "Files.hpp"
#include "PngImage.hpp"

#include "crplan/render/Charts.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/render/detail/WeightOctantLayout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

using crplan::test::PngImage;

namespace
{
    using crplan::test::fileStart;

    /// The same picture as PNG, SVG and PDF, each at the chart's size.
    void expectEachFormat(const std::function<void(const std::string &)> &draw, int width, int height)
    {
        crplan::test::TempDir dir;
        const auto png = dir.file("c.png"), svg = dir.file("c.svg"), pdf = dir.file("c.pdf");
        for (const auto &path : {png, svg, pdf})
            draw(path);
        EXPECT_EQ(fileStart(png, 8), std::string("\x89PNG\r\n\x1a\n", 8));
        const PngImage image(png);
        EXPECT_EQ(image.width(), width);
        EXPECT_EQ(image.height(), height);
        const std::string svgText = fileStart(svg);
        EXPECT_NE(svgText.find("<svg"), std::string::npos);
        EXPECT_NE(svgText.find("width=\"" + std::to_string(width) + "pt\""), std::string::npos);
        EXPECT_EQ(fileStart(pdf, 5), "%PDF-");
        EXPECT_NE(fileStart(pdf).find("/MediaBox [ 0 0 " + std::to_string(width) + " " + std::to_string(height) + " ]"),
                  std::string::npos);
        EXPECT_TRUE(crplan::test::temporaryFilesIn(std::filesystem::path(png).parent_path()).empty());
    }

    /// A small sweep: a grid of weight vectors, valid when λ is the largest component.
    std::vector<crplan::WeightOutcome> sweep()
    {
        std::vector<crplan::WeightOutcome> out;
        for (int i = 0; i <= 6; ++i)
            for (int j = 0; j <= 6 - i; ++j)
            {
                const double a = i, b = j, l = 6 - i - j;
                out.push_back({a, b, l, l >= std::max(a, b)});
            }
        return out;
    }

    std::vector<crplan::PlannerOutcome> comparison()
    {
        return {{"greedy_potential", 10, 7, 1, {0.1, 0.2, 0.15, 0.3, 0.12, 0.2, 0.22},
                 {{"eta1", {80, 90, 85}}, {"eta4", {40, 41}}}},
                {"RRTConnect", 10, 10, 0, std::vector<double>(10, 0.05), {{"eta1", {120, 140}}}},
                {"PRM", 4, 0, 4, {}, {}}};
    }
} // namespace

TEST(Charts, WeightOctantWritesEachFormatAtItsSize)
{
    expectEachFormat([](const std::string &path) { crplan::drawWeightOctant(sweep(), "weights", path); },
                     crplan::weightOctantWidth, crplan::weightOctantHeight);
}

TEST(Charts, ValidMarkerSitsWhereTheProjectionPutsItsWeight)
{
    crplan::test::TempDir dir;
    const auto png = dir.file("w.png");
    // The thesis reference vector (cos π/16, 0, sin π/16), valid; an invalid one far from it.
    const double a = std::cos(M_PI / 16), l = std::sin(M_PI / 16);
    // The invalid one lies between grid lines (azimuth 37.5°, polar angle 52.5°).
    const double phi = 37.5 * M_PI / 180, theta = 52.5 * M_PI / 180;
    const Eigen::Vector3d off(std::cos(phi) * std::sin(theta), std::sin(phi) * std::sin(theta), std::cos(theta));
    crplan::drawWeightOctant({{a, 0.0, l, true}, {off.x(), off.y(), off.z(), false}}, "two weights", png);
    const PngImage image(png);
    const crplan::detail::OctantProjection view(image.width(), image.height());
    const auto c = crplan::detail::validWeightColour;
    const Eigen::Vector2d valid = view.toPixel(Eigen::Vector3d(a, 0.0, l));
    EXPECT_TRUE(crplan::test::near(image.at(valid.x(), valid.y()), c.r, c.g, c.b));
    // The invalid marker is a ring: its centre stays background, its rim has the invalid colour.
    const Eigen::Vector2d invalid = view.toPixel(off);
    EXPECT_TRUE(crplan::test::near(image.at(invalid.x(), invalid.y()), 1, 1, 1));
    const auto r = crplan::detail::invalidWeightColour;
    EXPECT_TRUE(crplan::test::near(image.at(invalid.x() + 5.0, invalid.y()), r.r, r.g, r.b, 40));
    // A weight given unnormalised lands at the same place as its unit vector.
    const Eigen::Vector2d scaled = view.toPixel(Eigen::Vector3d(3 * a, 0.0, 3 * l).normalized());
    EXPECT_LT((scaled - valid).norm(), 1e-9);
}

TEST(Charts, PlannerComparisonWritesEachFormatAtItsSize)
{
    expectEachFormat([](const std::string &path) { crplan::drawPlannerComparison(comparison(), "planners", path); },
                     crplan::plannerComparisonWidth, crplan::plannerComparisonHeight(3));
}

TEST(Charts, BadInputThrowsAndWritesNothing)
{
    crplan::test::TempDir dir;
    using crplan::test::nothingAt;
    for (const std::string name : {"w.jpg", "w", "w.png.txt"})
    {
        EXPECT_THROW(crplan::drawWeightOctant(sweep(), "t", dir.file(name)), crplan::InputError) << name;
        EXPECT_THROW(crplan::drawPlannerComparison(comparison(), "t", dir.file(name)), crplan::InputError) << name;
        EXPECT_TRUE(nothingAt(dir.file(name)));
    }
    EXPECT_THROW(crplan::drawWeightOctant(sweep(), "t", dir.file("missing/w.png")), crplan::InputError);
    const auto png = dir.file("bad.png");
    EXPECT_THROW(crplan::drawWeightOctant({{NAN, 0, 1, true}}, "t", png), crplan::InputError);
    EXPECT_THROW(crplan::drawWeightOctant({{-1, 0, 1, true}}, "t", png), crplan::InputError);
    EXPECT_THROW(crplan::drawWeightOctant({{0, 0, 0, false}}, "t", png), crplan::InputError);
    auto tooMany = comparison();
    tooMany[0].solved = 11;
    EXPECT_THROW(crplan::drawPlannerComparison(tooMany, "t", png), crplan::InputError);
    auto tooManyCrashed = comparison();
    tooManyCrashed[0].crashed = 4; // 7 solved + 4 crashed of 10
    EXPECT_THROW(crplan::drawPlannerComparison(tooManyCrashed, "t", png), crplan::InputError);
    auto negativeTime = comparison();
    negativeTime[0].solveTimes[0] = -0.1;
    EXPECT_THROW(crplan::drawPlannerComparison(negativeTime, "t", png), crplan::InputError);
    // More planners than rows fit into ImageCanvas::maxSide, more measures than columns fit across.
    const std::vector<crplan::PlannerOutcome> tooTall(400, comparison()[2]);
    EXPECT_THROW(crplan::drawPlannerComparison(tooTall, "t", png), crplan::InputError);
    auto tooWide = comparison();
    for (int k = 0; k < 13; ++k)
        tooWide[0].measures.push_back({"m" + std::to_string(k), {1.0}});
    EXPECT_THROW(crplan::drawPlannerComparison(tooWide, "t", png), crplan::InputError);
    auto notFinite = comparison();
    notFinite[1].measures[0].second.push_back(INFINITY);
    EXPECT_THROW(crplan::drawPlannerComparison(notFinite, "t", png), crplan::InputError);
    EXPECT_THROW(crplan::drawPlannerComparison({}, "t", png), crplan::InputError);
    EXPECT_TRUE(nothingAt(png));
}
