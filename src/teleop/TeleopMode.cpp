#include "crplan/teleop/TeleopMode.hpp"

#include "crplan/core/BendingVector.hpp"
#include "crplan/core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace crplan
{
    const char *toString(TeleopMode mode)
    {
        switch (mode)
        {
        case TeleopMode::Position:
            return "position";
        case TeleopMode::IndependentVelocity:
            return "independent";
        case TeleopMode::CoupledVelocity:
            return "coupled";
        }
        return "unknown";
    }

    TeleopMode parseTeleopMode(const std::string &name, const std::string &where)
    {
        for (const TeleopMode mode :
             {TeleopMode::Position, TeleopMode::IndependentVelocity, TeleopMode::CoupledVelocity})
            if (name == toString(mode))
                return mode;
        throw InputError(where + ": unknown mode \"" + name + "\" (expected position, independent or coupled)");
    }

    Eigen::Vector2d Bend::vector() const
    {
        return {kappa * std::cos(phi), kappa * std::sin(phi)};
    }

    Bend Bend::fromVector(const Eigen::Vector2d &b, double phiIfStraight)
    {
        if (b.x() == 0.0 && b.y() == 0.0)
            return {0.0, wrapAngle(phiIfStraight)};
        return {std::hypot(b.x(), b.y()), wrapAngle(std::atan2(b.y(), b.x()))};
    }

    namespace
    {
        Bend positionMode(const Eigen::Vector2d &stick, double phiIfCentred,
                          const std::function<double(double)> &kappaMaxAt)
        {
            const double deflection = std::min(stick.norm(), 1.0);
            if (deflection == 0.0)
                return {0.0, phiIfCentred};
            const double phi = wrapAngle(std::atan2(stick.y(), stick.x()));
            return {kappaMaxAt(phi) * deflection, phi};
        }

        /// A step below κ = 0 passes through the straight shape to the opposite side (φ + π): the
        /// same shapes as a bend continued through zero, so the section never stalls there.
        Bend independentVelocity(const Bend &current, const Eigen::Vector2d &stick, const StepSizes &steps)
        {
            const double kappa = current.kappa + stick.x() * steps.deltaKappa;
            const double phi = current.phi + stick.y() * steps.deltaPhi;
            if (kappa < 0.0)
                return {-kappa, wrapAngle(phi + M_PI)};
            return {kappa, wrapAngle(phi)};
        }
    } // namespace

    Bend applyMode(TeleopMode mode, const Bend &current, const Eigen::Vector2d &stick, const StepSizes &steps,
                   const std::function<double(double)> &kappaMaxAt)
    {
        switch (mode)
        {
        case TeleopMode::Position:
            return positionMode(stick, current.phi, kappaMaxAt);
        case TeleopMode::IndependentVelocity:
            return independentVelocity(current, stick, steps);
        case TeleopMode::CoupledVelocity:
            return Bend::fromVector(current.vector() + steps.delta * stick, current.phi);
        }
        return current;
    }
} // namespace crplan
