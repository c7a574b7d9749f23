// The property of docs/trajectories.md §3, over the whole accepted ranges: for random paths (with
// repeated and nearly repeated states), rates in [bounds::lowestRate, bounds::highestRate] and
// speed and acceleration limits anywhere in (0, DBL_MAX], the trajectory CSV either is refused
// for its sample count, justly, or starts at the path's first state, passes every path state, ends
// at its last, and keeps every actuator's step within V/rate and its second difference within
// A/rate² (at rest before and after). CRPLAN_TRAJECTORY_CASES sets the number of cases (the issue's
// 10,000 locally; 60 by default, 6 under the sanitizers).
#include "Randomized.hpp"
#include "Robots.hpp"
#include "crplan/teleop/TrajectoryCsv.hpp"

#include "crplan/base/ShapeSampling.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/InputBounds.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/teleop/ActuatorTrajectory.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace crplan
{
    namespace
    {
        std::size_t cases()
        {
            if (const char *count = std::getenv("CRPLAN_TRAJECTORY_CASES"))
                return std::stoul(count);
            return test::sanitized() ? 6 : 60;
        }

        /// 10^x for x uniform in [log10 low, log10 high].
        double logUniform(ompl::RNG &rng, double low, double high)
        {
            return std::pow(10.0, rng.uniformReal(std::log10(low), std::log10(high)));
        }

        /// `value` within the accepted (0, DBL_MAX] (a product of draws may leave it).
        double accepted(double value)
        {
            return std::min(std::max(value, DBL_TRUE_MIN), DBL_MAX);
        }

        /// One to six states: random shapes within the limits, some repeated exactly, some moved
        /// by a relative 1e-13 … 1e-3 of their length (tiny segments: huge speed and acceleration
        /// limits for the parameter u).
        std::vector<Shape> randomPath(const Robot &robot, ompl::RNG &rng)
        {
            std::vector<Shape> path{sampleShape(robot, rng)};
            const int states = rng.uniformInt(1, 6);
            while (int(path.size()) < states)
            {
                const double kind = rng.uniform01();
                Shape next = kind < 0.6 ? sampleShape(robot, rng) : path.back();
                if (kind >= 0.8)
                {
                    const std::size_t i = std::size_t(rng.uniformInt(0, int(robot.size()) - 1));
                    const JonesLimits limits(robot.section(i));
                    const double s = next[i].s * (1.0 - logUniform(rng, 1e-13, 1e-3));
                    if (limits.contains({s, next[i].kappa, next[i].phi}))
                        next[i].s = s;
                }
                path.push_back(next);
            }
            return path;
        }

        std::vector<std::array<double, 3>> lengthsOf(const Robot &robot, const Shape &shape)
        {
            std::vector<std::array<double, 3>> out;
            for (std::size_t i = 0; i < shape.size(); ++i)
                out.push_back(JonesLimits(robot.section(i)).actuatorLengths(shape[i]));
            return out;
        }

        /// The largest change of any actuator from a to b: what the timing must spread (the test's own).
        double largestChange(const Robot &robot, const Shape &a, const Shape &b)
        {
            const auto la = lengthsOf(robot, a), lb = lengthsOf(robot, b);
            double largest = 0.0;
            for (std::size_t i = 0; i < la.size(); ++i)
                for (int j = 0; j < 3; ++j)
                    largest = std::max(largest, std::abs(lb[i][j] - la[i][j]));
            return largest;
        }

        /// Samples the limits allow at most, from the shortest rest-to-rest time T of each moving
        /// segment: T is within [L, 2L], L = max(Δ/V, 2·sqrt(Δ/A)) (the trapezoid's time Δ/V + V/A
        /// is at most 2Δ/V when it is reached, the triangle's 2·sqrt(Δ/A) is L), rounded up.
        double mostSamples(const Robot &robot, const std::vector<Shape> &path, const TrajectoryLimits &limits)
        {
            double samples = 1.0;
            for (std::size_t k = 0; k + 1 < path.size(); ++k)
            {
                const double travel = largestChange(robot, path[k], path[k + 1]);
                if (travel == 0.0)
                    continue;
                double shortest = travel / limits.maxSpeed;
                if (limits.maxAccel)
                    shortest = std::max(shortest, 2.0 * std::sqrt(travel / *limits.maxAccel));
                samples += std::floor(2.0 * shortest * limits.rate) + 1.0;
            }
            return samples;
        }

        struct Case
        {
            std::vector<Shape> path;
            ShapeInterpolation interpolation{ShapeInterpolation::ActuatorLengths};
            TrajectoryLimits limits;
        };

        /// Half the cases draw V and A anywhere in (0, DBL_MAX] (most of them are refused or give a
        /// sample per segment); the others from the path's first moving segment, so that it takes
        /// 1 to 2000 samples at a cruise speed or in a triangle, with A from V²/Δ / 100 to V²/Δ · 100.
        Case randomCase(const Robot &robot, ompl::RNG &rng)
        {
            Case c;
            c.path = randomPath(robot, rng);
            c.interpolation =
                rng.uniform01() < 0.75 ? ShapeInterpolation::ActuatorLengths : ShapeInterpolation::BendingVector;
            const double edge = rng.uniform01();
            c.limits.rate = edge < 0.05   ? bounds::lowestRate
                            : edge < 0.1 ? bounds::highestRate
                                          : logUniform(rng, bounds::lowestRate, bounds::highestRate);
            double travel = 0.0;
            for (std::size_t k = 0; k + 1 < c.path.size() && travel == 0.0; ++k)
                travel = largestChange(robot, c.path[k], c.path[k + 1]);
            const bool anywhere = rng.uniform01() < 0.5 || travel == 0.0;
            c.limits.maxSpeed = accepted(anywhere ? logUniform(rng, DBL_TRUE_MIN, DBL_MAX)
                                                  : c.limits.rate * travel / logUniform(rng, 1.0, 2000.0));
            if (rng.uniform01() < 2.0 / 3.0)
                c.limits.maxAccel =
                    accepted(anywhere ? logUniform(rng, DBL_TRUE_MIN, DBL_MAX)
                                      : c.limits.maxSpeed * c.limits.maxSpeed / travel * logUniform(rng, 1e-2, 1e2));
            return c;
        }

        std::string describe(const Case &c)
        {
            std::ostringstream out;
            out.precision(17);
            out << c.path.size() << " states, " << toString(c.interpolation) << ", rate " << c.limits.rate
                << " Hz, speed " << c.limits.maxSpeed << " cm/s, accel "
                << (c.limits.maxAccel ? std::to_string(*c.limits.maxAccel) : "none") << " cm/s²";
            return out.str();
        }

        /// The CSV's rows split into cells, the header first.
        std::vector<std::vector<std::string>> table(const std::string &csv)
        {
            std::vector<std::vector<std::string>> rows;
            std::istringstream in(csv);
            for (std::string line; std::getline(in, line);)
            {
                std::vector<std::string> &row = rows.emplace_back();
                std::istringstream cells(line);
                for (std::string cell; std::getline(cells, cell, ',');)
                    row.push_back(cell);
            }
            return rows;
        }

        double number(const std::string &cell)
        {
            return std::strtod(cell.c_str(), nullptr);
        }

        /// Checks one accepted case's CSV; returns false after the first failure (reported).
        bool checkCsv(const Robot &robot, const Case &c, const std::string &csv)
        {
            const auto rows = table(csv);
            const std::vector<std::string> &header = rows.front();
            const auto column = [&](const std::string &name)
            {
                for (std::size_t k = 0; k < header.size(); ++k)
                    if (header[k] == name)
                        return k;
                ADD_FAILURE() << "no column " << name;
                return std::size_t(0);
            };
            const auto shapeAt = [&](std::size_t row)
            {
                Shape shape;
                for (std::size_t i = 1; i <= robot.size(); ++i)
                    shape.push_back({number(rows[row][column("s" + std::to_string(i))]),
                                     number(rows[row][column("kappa" + std::to_string(i))]),
                                     number(rows[row][column("phi" + std::to_string(i))])});
                return shape;
            };
            const auto same = [](const Shape &a, const Shape &b)
            {
                for (std::size_t i = 0; i < a.size(); ++i)
                    if (a[i].s != b[i].s || a[i].kappa != b[i].kappa || a[i].phi != b[i].phi)
                        return false;
                return true;
            };
            const std::size_t samples = rows.size() - 1;
            EXPECT_LE(samples, bounds::trajectorySamples) << describe(c);
            // Every path state is a sample, in order, the first at t = 0 and the last the last row.
            EXPECT_TRUE(same(shapeAt(1), c.path.front())) << describe(c);
            EXPECT_TRUE(same(shapeAt(samples), c.path.back())) << "the last sample is not the path's last state; "
                                                                << describe(c);
            std::size_t next = 1;
            for (std::size_t row = 1; row <= samples && next < c.path.size(); ++row)
                while (next < c.path.size() && same(shapeAt(row), c.path[next]))
                    ++next;
            EXPECT_EQ(next, c.path.size()) << "path state " << next << " is no sample; " << describe(c);
            for (std::size_t row = 1; row <= samples; ++row)
                if (number(rows[row][column("t")]) != double(row - 1) / c.limits.rate)
                {
                    ADD_FAILURE() << "row " << row << ": t = " << rows[row][column("t")] << "; " << describe(c);
                    return false;
                }
            if (c.interpolation == ShapeInterpolation::ActuatorLengths)
                for (std::size_t row = 1; row <= samples; ++row)
                    if (rows[row][column("within_limits")] != "1")
                    {
                        ADD_FAILURE() << "row " << row << " leaves the Jones limits; " << describe(c);
                        return false;
                    }
            // Rounding of lengths of tens of cm, far below any step the hardware can make.
            constexpr double rounding = 1e-12, slack = 1.0 + 1e-9;
            const double step = c.limits.maxSpeed / c.limits.rate * slack + rounding;
            const double bend = c.limits.maxAccel
                                    ? *c.limits.maxAccel / c.limits.rate / c.limits.rate * slack + rounding
                                    : HUGE_VAL;
            for (std::size_t i = 1; i <= robot.size(); ++i)
                for (int j = 1; j <= 3; ++j)
                {
                    const std::size_t l = column("l" + std::to_string(i) + "_" + std::to_string(j));
                    // At rest before the first sample and after the last.
                    std::vector<double> x{number(rows[1][l])};
                    for (std::size_t row = 1; row <= samples; ++row)
                        x.push_back(number(rows[row][l]));
                    x.push_back(x.back());
                    for (std::size_t k = 1; k < x.size(); ++k)
                    {
                        if (std::abs(x[k] - x[k - 1]) > step)
                        {
                            ADD_FAILURE() << "l" << i << "_" << j << " moves " << std::abs(x[k] - x[k - 1])
                                          << " cm in one period, more than " << step << "; " << describe(c);
                            return false;
                        }
                        if (k + 1 < x.size() && std::abs(x[k + 1] - 2.0 * x[k] + x[k - 1]) > bend)
                        {
                            ADD_FAILURE() << "l" << i << "_" << j << " second difference "
                                          << std::abs(x[k + 1] - 2.0 * x[k] + x[k - 1]) << " cm, more than " << bend
                                          << "; " << describe(c);
                            return false;
                        }
                    }
                }
            return !::testing::Test::HasFailure();
        }

        std::string csvOf(const Robot &robot, const std::vector<TimedShape> &samples)
        {
            const TrajectoryCsv csv(robot);
            std::string text = csv.header();
            const SampleStatus status{"trajectory", sectionRange(0, robot.size())};
            for (const TimedShape &sample : samples)
                text += csv.row(sample.t, sample.shape, status);
            return text;
        }

        TEST(TrajectoryLimits, RandomPathsAndLimitsOverTheAcceptedRangesKeepEveryLimitInTheCsv)
        {
            const Robot robot = test::octArm();
            ompl::RNG rng(26);
            std::size_t accepted = 0, refused = 0;
            for (std::size_t n = 0; n < cases(); ++n)
            {
                const Case c = randomCase(robot, rng);
                std::vector<TimedShape> samples;
                try
                {
                    samples = timeParameterise(robot, MotionMode::Spatial, c.path, c.interpolation, c.limits);
                }
                catch (const InputError &e)
                {
                    // Refused only for the sample bound, and only when the limits ask for more than
                    // it (the bending check may slow a segment down by up to 10^4).
                    const std::string message = e.what();
                    ASSERT_NE(message.find(std::to_string(bounds::trajectorySamples) + " samples"), std::string::npos)
                        << message << "; " << describe(c);
                    const double most = mostSamples(robot, c.path, c.limits);
                    const double slowest = c.interpolation == ShapeInterpolation::ActuatorLengths ? 1.0 : 1e4;
                    ASSERT_GT(most * slowest, double(bounds::trajectorySamples)) << message << "; " << describe(c);
                    ++refused;
                    continue;
                }
                ASSERT_TRUE(checkCsv(robot, c, csvOf(robot, samples))) << "case " << n;
                ++accepted;
            }
            std::cout << accepted << " trajectories checked, " << refused << " refused for their sample count\n";
            EXPECT_GT(accepted, refused / 4);
        }
    } // namespace
} // namespace crplan
