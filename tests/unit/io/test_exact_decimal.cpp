// exactDecimal: every double's text reads back as the same bits (strtod, as the readers use), and
// is never longer than the shortest printf text that does.
#include "crplan/io/ExactDecimal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

namespace
{
    using crplan::io::exactDecimal;

    std::uint64_t bitsOf(double value)
    {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &value, sizeof bits);
        return bits;
    }

    double readBack(const std::string &text)
    {
        char *end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        EXPECT_EQ(end, text.c_str() + text.size()) << text;
        return value;
    }

    /// The shortest text printf's %.Ng gives that reads back as `value` (N = 1 … 17).
    std::string shortestPrintf(double value)
    {
        char text[40];
        for (int digits = 1;; ++digits)
        {
            std::snprintf(text, sizeof text, "%.*g", digits, value);
            if (digits == 17 || bitsOf(std::strtod(text, nullptr)) == bitsOf(value))
                return text;
        }
    }

    void expectExactAndShortest(double value)
    {
        const std::string text = exactDecimal(value);
        EXPECT_EQ(bitsOf(readBack(text)), bitsOf(value)) << text;
        EXPECT_LE(text.size(), shortestPrintf(value).size()) << text << " is longer than " << shortestPrintf(value);
    }
} // namespace

TEST(ExactDecimal, AwkwardValuesReadBackBitForBit)
{
    using limits = std::numeric_limits<double>;
    for (const double value :
         {0.0, -0.0, 0.1, 1.0 / 3.0, -2.0 / 3.0, 1e-300, 1e300, limits::max(), -limits::max(), limits::min(),
          limits::denorm_min(), -limits::denorm_min(), limits::min() - limits::denorm_min(), limits::epsilon(),
          std::nextafter(1.0, 2.0), std::nextafter(0.3, 0.0), 9007199254740993.0, 123456789012345678.0,
          0.3 - 1e-17, 12.566370614359172 /* 4π, a κ·s */})
        expectExactAndShortest(value);
}

TEST(ExactDecimal, RandomBitPatternsReadBackBitForBit)
{
    std::mt19937_64 random(24);
    for (int i = 0; i < 20000; ++i)
    {
        const std::uint64_t bits = random();
        double value = 0.0;
        std::memcpy(&value, &bits, sizeof value);
        if (std::isfinite(value))
            expectExactAndShortest(value);
    }
}

TEST(ExactDecimal, KnownTexts)
{
    EXPECT_EQ(exactDecimal(0.1), "0.1");
    EXPECT_EQ(exactDecimal(-0.0), "-0");
    EXPECT_EQ(exactDecimal(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(exactDecimal(std::numeric_limits<double>::denorm_min()), "5e-324");
    EXPECT_EQ(exactDecimal(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
    EXPECT_EQ(exactDecimal(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(exactDecimal(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_EQ(readBack(exactDecimal(-std::numeric_limits<double>::infinity())), -std::numeric_limits<double>::infinity());
    EXPECT_TRUE(std::isnan(readBack(exactDecimal(std::nan("")))));
}

TEST(ExactDecimal, AppendsToARow)
{
    std::string row = "t,";
    crplan::io::appendExactDecimal(row, 2.5);
    row += ',';
    crplan::io::appendExactDecimal(row, -1e-7);
    EXPECT_EQ(row, "t,2.5,-1e-07");
}
