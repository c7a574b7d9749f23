#pragma once
// A path of shapes turned into samples at a fixed rate that a driver can send to the actuators
// (docs/trajectories.md): densified, and timed so that no actuator moves too fast.
#include "crplan/core/ActuatorInterpolation.hpp"
#include "crplan/core/Kinematics.hpp"
#include "crplan/core/MotionMode.hpp"

#include <optional>
#include <vector>

namespace crplan
{
    struct TrajectoryLimits
    {
        double rate{100.0};             ///< samples per second
        double maxSpeed{1.0};           ///< cm/s, every actuator
        std::optional<double> maxAccel; ///< cm/s², every actuator; none: speed limit only
    };

    struct TimedShape
    {
        double t{0.0};
        Shape shape;
        std::size_t segment{0}; ///< the path segment (states segment → segment + 1) it lies on
    };

    /// Samples 1/rate apart from the path's first state to its last, both included, every path
    /// state itself a sample. Each segment starts and ends at rest and lasts a whole number of
    /// sample periods, at least one; in between its parameter follows a trapezoidal profile (a
    /// constant speed without an acceleration limit). Between consecutive samples no actuator's
    /// length changes by more than maxSpeed/rate, and its second difference stays within
    /// maxAccel/rate². InputError for a rate outside [bounds::lowestRate, bounds::highestRate],
    /// limits that are not positive and finite, more than bounds::trajectorySamples samples (counted
    /// before any is made), an empty path or one with the wrong section count.
    std::vector<TimedShape> timeParameterise(const Robot &robot, MotionMode motion, const std::vector<Shape> &path,
                                             ShapeInterpolation interpolation, const TrajectoryLimits &limits);
} // namespace crplan
