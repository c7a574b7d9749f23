#pragma once
// The single-section control modes of docs/teleoperation.md §3-5 (eq. 5-15), applied to a bend.
#include <Eigen/Core>

#include <functional>
#include <string>

namespace crplan
{
    enum class TeleopMode
    {
        Position,            ///< eq. 5-7: the stick's deflection is the bend
        IndependentVelocity, ///< eq. 8-10: x changes κ, y changes φ
        CoupledVelocity      ///< eq. 11-15: the stick pushes the bending vector
    };

    const char *toString(TeleopMode mode);
    /// "position", "independent" or "coupled"; InputError naming `where` otherwise.
    TeleopMode parseTeleopMode(const std::string &name, const std::string &where);

    /// Steps per control tick (the thesis' values, docs/teleoperation.md §7).
    struct StepSizes
    {
        double delta{0.0005};      ///< coupled velocity, 1/cm
        double deltaKappa{0.0001}; ///< independent velocity, 1/cm
        double deltaPhi{0.001};    ///< independent velocity, rad
    };

    /// A bend in polar form. φ is kept when κ = 0, so that independent velocity can turn a
    /// straight section's bending plane before bending it.
    struct Bend
    {
        double kappa{0.0};
        double phi{0.0};

        Eigen::Vector2d vector() const; ///< (κ cos φ, κ sin φ)
        static Bend fromVector(const Eigen::Vector2d &b, double phiIfStraight);
    };

    /// The bend after one tick of `mode` with the normalised, mounted stick (x, y). Position mode
    /// needs the curvature bound in each direction (`kappaMaxAt(φ)`); the velocity modes leave the
    /// bound to the caller's clamp. Position mode counts a deflection beyond the unit circle (a square
    /// stick's corners) as 1.
    Bend applyMode(TeleopMode mode, const Bend &current, const Eigen::Vector2d &stick, const StepSizes &steps,
                   const std::function<double(double)> &kappaMaxAt);
} // namespace crplan
