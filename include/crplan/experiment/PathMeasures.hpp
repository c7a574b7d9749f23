#pragma once
// Path quality measures η1…η6 of docs/path-measures.md (eq. 63-68) for a path of configurations.
#include "crplan/core/Kinematics.hpp"
#include "crplan/potential/Potentials.hpp"
#include "crplan/core/Robot.hpp"

#include <vector>

namespace crplan
{
    struct PathMeasures
    {
        double eta1{0}; ///< workspace path length: Σ ‖ΔQ^XYZ‖ (eq. 63)
        double eta2{0}; ///< Σ over configurations of U_obs
        double eta3{0}; ///< max over configurations of U_obs
        double eta4{0}; ///< actuator-length change: Σ Σ_j |Δl_j| (air / energy used)
        double eta5{0}; ///< Σ over configurations and sections of κ/κ_max(s, φ), where κ_max > 0
        double eta6{0}; ///< max over configurations and sections of κ/κ_max(s, φ), where κ_max > 0
    };

    /// η1…η6 of `path` (every configuration, start first); η2/η3 use `obstacle` (U_obs per
    /// configuration, evaluated on its 16-samples-per-section backbone as the planners do; +inf on
    /// contact). InputError on an empty path or a configuration without one shape per section.
    PathMeasures measurePath(const Robot &robot, const std::vector<Shape> &path, const ObstaclePotential &obstacle);
} // namespace crplan
