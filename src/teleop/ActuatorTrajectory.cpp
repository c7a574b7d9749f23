#include "crplan/teleop/ActuatorTrajectory.hpp"

#include "crplan/core/ActuatorInterpolation.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/JonesLimits.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace crplan
{
    namespace
    {
        void checkPositive(double value, const char *what)
        {
            if (!(value > 0.0 && std::isfinite(value)))
                throw InputError(std::string("trajectory: ") + what + " must be a positive number, not " +
                                 std::to_string(value));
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
                    // 1/v + v/a = T, the smaller root: the trapezoid that takes exactly T.
                    const double a = *accel_, discriminant = std::max(a * a * duration * duration - 4.0 * a, 0.0);
                    cruise_ = 0.5 * (a * duration - std::sqrt(discriminant));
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

            /// The samples after `from` up to and including `to`, or none when the actuators do not move.
            std::vector<Shape> samples(const Shape &from, const Shape &to) const
            {
                const double travel = largestActuatorChange(from, to);
                if (travel == 0.0)
                    return {};
                const double v = limits_.maxSpeed / travel;
                const std::optional<double> a =
                    limits_.maxAccel ? std::optional<double>(*limits_.maxAccel / travel) : std::nullopt;
                // The bending-vector interpolation moves actuators faster than its chord in places:
                // slow the segment down (speed by k, acceleration by k²) until the samples keep the limits.
                for (double k = 1.0; k < 1e4; k *= 1.05)
                {
                    const std::optional<double> slowed = a ? std::optional<double>(*a / (k * k)) : std::nullopt;
                    const std::vector<Shape> out = sampled(from, to, shortestDuration(v / k, slowed), slowed);
                    if (interpolation_ == ShapeInterpolation::ActuatorLengths || keepsLimits(from, out))
                        return out;
                }
                throw InputError("trajectory: no timing keeps the actuator limits on a segment");
            }

        private:
            std::vector<Shape> sampled(const Shape &from, const Shape &to, double duration,
                                       std::optional<double> accel) const
            {
                // A whole number of periods: a little slower than the shortest time, never faster.
                const auto periods = std::size_t(std::ceil(duration * limits_.rate - 1e-9));
                const SegmentProfile profile(double(periods) / limits_.rate, accel);
                std::vector<Shape> out;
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
                        largest = std::max(largest, std::abs(b[j] - a[j]));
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
        checkPositive(limits.rate, "rate");
        checkPositive(limits.maxSpeed, "maximum actuator speed");
        if (limits.maxAccel)
            checkPositive(*limits.maxAccel, "maximum actuator acceleration");
        if (path.empty())
            throw InputError("trajectory: the path has no states");
        for (const Shape &state : path)
            robot.expectOnePerSection(state.size(), "trajectory: path state");

        const SegmentTiming timing(robot, motion, interpolation, limits);
        std::vector<TimedShape> out{{0.0, path.front(), 0}};
        std::size_t tick = 0;
        for (std::size_t segment = 0; segment + 1 < path.size(); ++segment)
            for (Shape &shape : timing.samples(path[segment], path[segment + 1]))
                out.push_back({double(++tick) / limits.rate, std::move(shape), segment});
        return out;
    }
} // namespace crplan
