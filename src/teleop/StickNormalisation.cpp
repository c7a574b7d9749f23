#include "crplan/teleop/StickNormalisation.hpp"

#include "crplan/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace crplan
{
    double normaliseAxis(double raw, const AxisCalibration &calibration)
    {
        const double halfRange = 0.5 * calibration.range;
        if (!(calibration.deadZone >= 0.0 && calibration.deadZone < halfRange))
            throw InputError("axis calibration: dead zone " + std::to_string(calibration.deadZone) +
                             " must be in [0, range/2 = " + std::to_string(halfRange) + ")");
        const double offset = raw - calibration.centre;
        if (!(std::abs(offset) > calibration.deadZone))
            return 0.0;
        const double scaled = (std::abs(offset) - calibration.deadZone) / (halfRange - calibration.deadZone);
        return std::copysign(std::min(scaled, 1.0), offset);
    }

    double normaliseThrottle(double raw, const ThrottleCalibration &calibration)
    {
        if (!(calibration.min < calibration.max))
            throw InputError("throttle calibration: min " + std::to_string(calibration.min) + " must be below max " +
                             std::to_string(calibration.max));
        const double z = 1.0 - (raw - calibration.min) / (calibration.max - calibration.min);
        return std::clamp(z, 0.0, 1.0);
    }

    Eigen::Vector2d Mounting::apply(const Eigen::Vector2d &stick) const
    {
        const Eigen::Vector2d flipped(stick.x(), flipY ? -stick.y() : stick.y());
        const double c = std::cos(angle), s = std::sin(angle);
        return {c * flipped.x() - s * flipped.y(), s * flipped.x() + c * flipped.y()};
    }
} // namespace crplan
