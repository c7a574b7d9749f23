// Conservative advancement (docs/motion-model.md §4) on margin excesses of known shape: a clear
// motion is certified, one that dips below the margin is refused, the certified prefix ends just
// before the first dip, and a grazing motion costs bounded work.
#include "crplan/core/ConservativeAdvancement.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace crplan
{
    namespace
    {
        /// e(t) = depth + slope·|t − centre|: Lipschitz with constant `slope`.
        MarginExcess vee(double centre, double depth, double slope, unsigned *calls = nullptr)
        {
            return [=](double t, double) mutable
            {
                if (calls)
                    ++*calls;
                return depth + slope * std::abs(t - centre);
            };
        }

        TEST(ConservativeAdvancement, CertifiesAMotionThatStaysClear)
        {
            const MarginExcess e = vee(0.4, 0.2, 10.0);
            EXPECT_TRUE(certifyMotion(10.0, e(0.0, 0.0), e(1.0, 0.0), e));
            EXPECT_EQ(certifiedPrefix(10.0, e(0.0, 0.0), e(1.0, 0.0), e), 1.0);
        }

        TEST(ConservativeAdvancement, RefusesAMotionThatDipsBelowTheMargin)
        {
            // Negative only on |t − 0.4| < 0.01: clear ends, and a rate bound that holds.
            const MarginExcess e = vee(0.4, -0.1, 10.0);
            EXPECT_FALSE(certifyMotion(10.0, e(0.0, 0.0), e(1.0, 0.0), e));
            const double prefix = certifiedPrefix(10.0, e(0.0, 0.0), e(1.0, 0.0), e);
            EXPECT_LT(prefix, 0.39);
            EXPECT_GT(prefix, 0.39 - 1e-3);
            EXPECT_GT(e(prefix, 0.0), 0.0);
        }

        TEST(ConservativeAdvancement, FindsANarrowDipWithTheTrueRate)
        {
            // A dip however narrow is found when the rate bound is the true one.
            for (const double width : {1e-2, 1e-4})
            {
                const double slope = 1.0 / width;
                const MarginExcess e = vee(0.6, -1.0, slope);
                EXPECT_FALSE(certifyMotion(slope, e(0.0, 0.0), e(1.0, 0.0), e)) << width;
            }
        }

        TEST(ConservativeAdvancement, AGrazingMotionIsRefusedWithBoundedWork)
        {
            unsigned calls = 0;
            const double centre = 1.0 / M_PI; // never a bisection point
            const MarginExcess e = vee(centre, 0.0, 10.0, &calls);
            CertificationSettings settings;
            EXPECT_FALSE(certifyMotion(10.0, e(0.0, 0.0), e(1.0, 0.0), e, settings));
            EXPECT_LT(calls, 200u);
            settings.maxEvaluations = 5;
            // Clear by 1e-6 at its closest, with a smooth (quadratic) approach: certifiable only
            // with stretches far below the resolution, so it is refused after a few evaluations.
            const MarginExcess tight = [&calls, centre](double t, double)
            {
                ++calls;
                return 1e-6 + 5.0 * (t - centre) * (t - centre);
            };
            const double start = tight(0.0, 0.0), end = tight(1.0, 0.0);
            calls = 0;
            EXPECT_FALSE(certifyMotion(10.0, start, end, tight, settings));
            EXPECT_EQ(calls, 5u);
        }

        TEST(ConservativeAdvancement, InvalidEndsAreNeverCertified)
        {
            const MarginExcess e = vee(0.5, 1.0, 0.0);
            EXPECT_FALSE(certifyMotion(0.0, 0.0, 1.0, e));
            EXPECT_FALSE(certifyMotion(0.0, 1.0, -1.0, e));
            EXPECT_EQ(certifiedPrefix(0.0, -1.0, 1.0, e), 0.0);
            // A standing arm is certified by its own clearance.
            EXPECT_TRUE(certifyMotion(0.0, 1.0, 1.0, e));
        }
    } // namespace
} // namespace crplan
