// The vector elementary functions (VectorMath.hpp) against the scalar ones: close to them, and
// each lane's result independent of what the other lanes hold (the prefix tree and the
// per-candidate evaluation rely on it to agree to the bit).
#include "crplan/core/detail/VectorMath.hpp"

#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cmath>

namespace crplan
{
    namespace
    {
        /// |a − b| within `ulps` units in the last place of b (and of 1e-300 near zero).
        bool withinUlps(double a, double b, double ulps)
        {
            const double unit = std::max(std::abs(std::nextafter(b, INFINITY) - b), 1e-300);
            return std::abs(a - b) <= ulps * unit;
        }
    } // namespace

    TEST(VectorMath, Atan2IsTheScalarOneToAFewUlps)
    {
        ompl::RNG rng(3);
        // Axes, quadrants, tiny and huge ratios, signed zeros.
        std::vector<std::pair<double, double>> args = {{0.0, 1.0},   {0.0, -1.0},  {1.0, 0.0},     {-1.0, 0.0},
                                                       {-0.0, 1.0},  {-0.0, -1.0}, {1e-300, 1.0},  {1.0, 1e-300},
                                                       {3.0, -4.0},  {-3.0, -4.0}, {1e-13, 30.0},  {30.0, -1e-13},
                                                       {1e200, 1.0}, {2.0, 2.0},   {-5.0, 1e-200}, {0.0, 0.0}};
        for (int n = 0; n < 4000; ++n)
            args.emplace_back(rng.uniformReal(-100.0, 100.0), rng.uniformReal(-100.0, 100.0));
        for (std::size_t n = 0; n + 4 <= args.size(); n += 4)
        {
            double y[4], x[4], out[4];
            for (int k = 0; k < 4; ++k)
                std::tie(y[k], x[k]) = args[n + std::size_t(k)];
            atan2x4(y, x, out);
            for (int k = 0; k < 4; ++k)
                EXPECT_TRUE(withinUlps(out[k], std::atan2(y[k], x[k]), 4))
                    << "atan2(" << y[k] << ", " << x[k] << ") = " << out[k] << ", scalar " << std::atan2(y[k], x[k]);
        }
    }

    TEST(VectorMath, SinAndCosAreTheScalarOnesToAFewUlps)
    {
        ompl::RNG rng(4);
        for (int n = 0; n < 2000; ++n)
        {
            double x[4], s[4], c[4];
            for (double &v : x)
                v = n == 0 ? 0.0 : rng.uniformReal(-0.5, 0.5) * std::pow(10.0, rng.uniformInt(-12, 1));
            sincos4(x, s, c);
            for (int k = 0; k < 4; ++k)
            {
                EXPECT_TRUE(withinUlps(s[k], std::sin(x[k]), 4)) << "sin(" << x[k] << ")";
                EXPECT_TRUE(withinUlps(c[k], std::cos(x[k]), 4)) << "cos(" << x[k] << ")";
            }
        }
    }

    TEST(VectorMath, EachLaneDependsOnItsOwnArgumentsOnly)
    {
        ompl::RNG rng(5);
        for (int n = 0; n < 2000; ++n)
        {
            const double y = rng.uniformReal(-50.0, 50.0), x = n % 7 == 0 ? 0.0 : rng.uniformReal(-50.0, 50.0);
            const int lane = rng.uniformInt(0, 3);
            double ys[4], xs[4], alone[4], mixed[4];
            for (int k = 0; k < 4; ++k)
            {
                ys[k] = y;
                xs[k] = x;
            }
            atan2x4(ys, xs, alone);
            double sinAlone[4], cosAlone[4], sinMixed[4], cosMixed[4];
            sincos4(ys, sinAlone, cosAlone);
            // Other lanes: anything finite, including what the vector code treats specially.
            const double others[] = {0.0, -0.0, 1e-310, 1e300, rng.uniformReal(-1e3, 1e3)};
            for (int k = 0; k < 4; ++k)
                if (k != lane)
                {
                    ys[k] = others[rng.uniformInt(0, 4)];
                    xs[k] = others[rng.uniformInt(0, 4)];
                }
            atan2x4(ys, xs, mixed);
            sincos4(ys, sinMixed, cosMixed);
            EXPECT_EQ(mixed[lane], alone[0]) << "atan2(" << y << ", " << x << ") in lane " << lane;
            EXPECT_EQ(sinMixed[lane], sinAlone[0]);
            EXPECT_EQ(cosMixed[lane], cosAlone[0]);
        }
    }
} // namespace crplan
