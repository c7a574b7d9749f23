#pragma once
// From raw joystick readings to the normalised stick of docs/teleoperation.md §1-2 (eq. 1-4).
#include <Eigen/Core>

namespace crplan
{
    /// A stick axis: its rest value x_c, full span x_range and dead-zone half-width σ (raw units).
    struct AxisCalibration
    {
        double centre{0.0};
        double range{2.0};
        double deadZone{0.0};
    };

    /// Eq. 1: 0 within the dead zone, rising continuously from its edge to ±1 at the ends of the
    /// range; readings beyond the range are clamped to [−1, 1]. InputError when σ ≥ x_range/2.
    double normaliseAxis(double raw, const AxisCalibration &calibration);

    /// A throttle's raw minimum and maximum.
    struct ThrottleCalibration
    {
        double min{-1.0};
        double max{1.0};
    };

    /// Eq. 2: the raw minimum gives 1 and the raw maximum 0, clamped to [0, 1]. InputError when
    /// min ≥ max.
    double normaliseThrottle(double raw, const ThrottleCalibration &calibration);

    /// How the stick is mounted relative to the section's x and y axes (eq. 3-4): the stick's y
    /// axis is reversed first when `flipY`, then the deflection is rotated by `angle` (rad).
    struct Mounting
    {
        double angle{0.0};
        bool flipY{false};

        Eigen::Vector2d apply(const Eigen::Vector2d &stick) const;

        /// The thesis' Air-Octor matrix of eq. 3-4, a reflection: flip y, then rotate by 5π/6.
        static Mounting thesisAirOctor() { return {5.0 * M_PI / 6.0, true}; }
    };
} // namespace crplan
