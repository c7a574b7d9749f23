#include "crplan/teleop/ActuatorTrajectory.hpp"

#include "crplan/core/ActuatorInterpolation.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/InputBounds.hpp"
#include "crplan/core/JonesLimits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace crplan
{
    namespace
    {
        /// A limit or count for a message: "0.001", "1000000", "3.1e+13".
        std::string text(double value)
        {
            char out[32];
            std::snprintf(out, sizeof out, "%.15g", value);
            return out;
        }

        void checkPositive(double value, const char *what)
        {
            if (!(value > 0.0 && std::isfinite(value)))
                throw InputError(std::string("trajectory: ") + what + " must be a positive number, not " + text(value));
        }

        /// Rest-to-rest motion of a parameter u from 0 to 1 in `duration` seconds: constant speed,
        /// or with `accel` (1/s²) the trapezoid of that acceleration and the cruise speed that
        /// takes exactly `duration`.
        class SegmentProfile
        {
        public:
            SegmentProfile(double duration, std::optional<double> accel)
                : duration_(duration)
                , accel_(accel)
            {
                if (accel_)
                {
                    // 1/v + v/a = T, the smaller root: the trapezoid that takes exactly T. Written
                    // 2/(T·(1 + sqrt(1 − 4/(aT²)))), not (aT − sqrt(a²T² − 4a))/2, which cancels to
                    // noise when aT² is large and overflows with a²; aT² < 4 is only rounding.
                    const double a = *accel_, root = std::sqrt(std::max(1.0 - 4.0 / (a * duration * duration), 0.0));
                    cruise_ = 2.0 / (duration * (1.0 + root));
                }
            }

            double at(double t) const
            {
                if (t >= duration_)
                    return 1.0;
                if (!accel_)
                    return t / duration_;
                const double a = *accel_, ramp = cruise_ / a;
                if (t < ramp)
                    return 0.5 * a * t * t;
                if (t > duration_ - ramp)
                    return 1.0 - 0.5 * a * (duration_ - t) * (duration_ - t);
                return cruise_ * (t - 0.5 * ramp);
            }

        private:
            double duration_;
            std::optional<double> accel_;
            double cruise_{0.0};
        };

        /// The shortest rest-to-rest time for u from 0 to 1 at speed ≤ v and acceleration ≤ a (1/s, 1/s²).
        double shortestDuration(double v, std::optional<double> a)
        {
            if (!a)
                return 1.0 / v;
            if (v * v / *a >= 1.0)
                return 2.0 / std::sqrt(*a);
            return 1.0 / v + v / *a;
        }

        std::string samplesBound()
        {
            return std::to_string(bounds::trajectorySamples) + " samples a trajectory may have";
        }

        class SegmentTiming
        {
        public:
            SegmentTiming(const Robot &robot, MotionMode motion, ShapeInterpolation interpolation,
                          const TrajectoryLimits &limits)
                : robot_(robot)
                , motion_(motion)
                , interpolation_(interpolation)
                , limits_(limits)
            {
            }

            /// Sample periods of the segment from `from` to `to` at its shortest time: 0 when the
            /// actuators do not move, else at least 1; infinite or NaN when the limits allow no
            /// representable time. What samples() makes of it unless the bending check slows it.
            double periods(const Shape &from, const Shape &to) const
            {
                const double travel = largestActuatorChange(from, to);
                if (travel == 0.0)
                    return 0.0;
                const auto [v, a] = parameterLimits(travel);
                return wholePeriods(shortestDuration(v, a));
            }

            /// The samples after `from` up to and including `to`, or none when the actuators do not
            /// move; InputError when they would be more than `room`.
            std::vector<Shape> samples(const Shape &from, const Shape &to, std::size_t room) const
            {
                const double travel = largestActuatorChange(from, to);
                if (travel == 0.0)
                    return {};
                const auto [v, a] = parameterLimits(travel);
                // The bending-vector interpolation moves actuators faster than its chord in places:
                // slow the segment down (speed by k, acceleration by k²) until the samples keep the limits.
                for (double k = 1.0; k < 1e4; k *= 1.05)
                {
                    const std::optional<double> slowed = a ? std::optional<double>(*a / (k * k)) : std::nullopt;
                    const std::vector<Shape> out = sampled(from, to, shortestDuration(v / k, slowed), slowed, room);
                    if (interpolation_ == ShapeInterpolation::ActuatorLengths || keepsLimits(from, out))
                        return out;
                }
                throw InputError("trajectory: no timing keeps the actuator limits on a segment");
            }

        private:
            /// u's speed and acceleration limits on a segment whose largest actuator change is
            /// `travel`; an acceleration limit too large to hold in a double is none.
            std::pair<double, std::optional<double>> parameterLimits(double travel) const
            {
                std::optional<double> a;
                if (limits_.maxAccel && std::isfinite(*limits_.maxAccel / travel))
                    a = *limits_.maxAccel / travel;
                return {limits_.maxSpeed / travel, a};
            }

            /// A whole number of periods, at least one: a little slower than `duration`, never
            /// faster. A NaN stays NaN (std::max returns its first argument when unordered).
            double wholePeriods(double duration) const
            {
                return std::max(std::ceil(duration * limits_.rate - 1e-9), 1.0);
            }

            std::vector<Shape> sampled(const Shape &from, const Shape &to, double duration,
                                       std::optional<double> accel, std::size_t room) const
            {
                const double whole = wholePeriods(duration);
                if (!(whole <= double(room)))
                    throw InputError("trajectory: a segment slowed down to keep the actuator limits (bending "
                                     "interpolation) takes more than the " +
                                     samplesBound() + ": lower the rate or raise the limits");
                const auto periods = std::size_t(whole);
                const SegmentProfile profile(double(periods) / limits_.rate, accel);
                std::vector<Shape> out;
                out.reserve(periods);
                for (std::size_t k = 1; k <= periods; ++k)
                    out.push_back(interpolate(from, to, k == periods ? 1.0 : profile.at(double(k) / limits_.rate)));
                return out;
            }

            Shape interpolate(const Shape &from, const Shape &to, double u) const
            {
                Shape out(from.size());
                for (std::size_t i = 0; i < from.size(); ++i)
                    out[i] = interpolateShape(robot_.section(i), motion_, interpolation_, from[i], to[i], u);
                return out;
            }

            double largestActuatorChange(const Shape &from, const Shape &to) const
            {
                double largest = 0.0;
                for (std::size_t i = 0; i < from.size(); ++i)
                {
                    const JonesLimits limits(robot_.section(i));
                    const auto a = limits.actuatorLengths(from[i]), b = limits.actuatorLengths(to[i]);
                    for (int j = 0; j < 3; ++j)
                        if (!(std::abs(b[j] - a[j]) <= largest)) // a NaN is kept, to be refused
                            largest = std::abs(b[j] - a[j]);
                }
                return largest;
            }

            /// First and (with an acceleration limit) second differences of every actuator within
            /// the limits, from rest at `from` to rest at the last sample. The first and last steps
            /// keep half the second-difference bound, so that two segments meeting at rest keep it
            /// across their common sample.
            bool keepsLimits(const Shape &from, const std::vector<Shape> &samples) const
            {
                const double period = 1.0 / limits_.rate, slack = 1.0 + 1e-9;
                const double step = limits_.maxSpeed * period * slack;
                const double bend = limits_.maxAccel ? *limits_.maxAccel * period * period * slack : HUGE_VAL;
                std::vector<std::vector<std::array<double, 3>>> lengths;
                lengths.push_back(actuatorLengths(from));
                for (const Shape &shape : samples)
                    lengths.push_back(actuatorLengths(shape));
                const std::size_t last = lengths.size() - 1;
                for (std::size_t k = 1; k <= last; ++k)
                    for (std::size_t i = 0; i < from.size(); ++i)
                        for (int j = 0; j < 3; ++j)
                        {
                            const double change = std::abs(lengths[k][i][j] - lengths[k - 1][i][j]);
                            if (change > step || ((k == 1 || k == last) && change > 0.5 * bend))
                                return false;
                            if (k < last &&
                                std::abs(lengths[k + 1][i][j] - 2.0 * lengths[k][i][j] + lengths[k - 1][i][j]) > bend)
                                return false;
                        }
                return true;
            }

            std::vector<std::array<double, 3>> actuatorLengths(const Shape &shape) const
            {
                std::vector<std::array<double, 3>> out;
                for (std::size_t i = 0; i < shape.size(); ++i)
                    out.push_back(JonesLimits(robot_.section(i)).actuatorLengths(shape[i]));
                return out;
            }

            const Robot &robot_;
            MotionMode motion_;
            ShapeInterpolation interpolation_;
            TrajectoryLimits limits_;
        };
    } // namespace

    std::vector<TimedShape> timeParameterise(const Robot &robot, MotionMode motion, const std::vector<Shape> &path,
                                             ShapeInterpolation interpolation, const TrajectoryLimits &limits)
    {
        if (!(limits.rate >= bounds::lowestRate && limits.rate <= bounds::highestRate))
            throw InputError("trajectory: the rate must be between " + text(bounds::lowestRate) + " and " +
                             text(bounds::highestRate) + " samples per second, not " + text(limits.rate));
        checkPositive(limits.maxSpeed, "maximum actuator speed");
        if (limits.maxAccel)
            checkPositive(*limits.maxAccel, "maximum actuator acceleration");
        if (path.empty())
            throw InputError("trajectory: the path has no states");
        for (const Shape &state : path)
            robot.expectOnePerSection(state.size(), "trajectory: path state");

        // The sample count, bounded before any sample is made (bounds::trajectorySamples).
        const SegmentTiming timing(robot, motion, interpolation, limits);
        double planned = 1.0;
        for (std::size_t segment = 0; segment + 1 < path.size(); ++segment)
            planned += timing.periods(path[segment], path[segment + 1]);
        if (!(planned <= double(bounds::trajectorySamples)))
            throw InputError("trajectory: at " + text(limits.rate) + " samples per second within these "
                             "actuator limits the path takes " +
                             (std::isfinite(planned) ? "at least " + text(planned) : std::string("too many")) +
                             " samples, more than the " + samplesBound() +
                             ": lower the rate or raise the maximum actuator speed or acceleration");

        std::vector<TimedShape> out{{0.0, path.front(), 0}};
        for (std::size_t segment = 0; segment + 1 < path.size(); ++segment)
            for (Shape &shape : timing.samples(path[segment], path[segment + 1], bounds::trajectorySamples - out.size()))
                out.push_back({double(out.size()) / limits.rate, std::move(shape), segment});
        return out;
    }
} // namespace crplan
