#pragma once
// Path quality measures η1…η6 of SPEC §8 (eq. 63-68) for a path of configurations.
#include "crplan/Kinematics.hpp"
#include "crplan/Potentials.hpp"
#include "crplan/Robot.hpp"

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

    /// ‖ΔQ^XYZ‖ between two configurations (one term of η1, eq. 63): the Euclidean norm of the
    /// change of all section end-points taken as one 3n-vector. InputError unless both shapes have
    /// one entry per section.
    double workspaceStep(const Robot &robot, const Shape &a, const Shape &b);

    /// Σ_j |Δl_j| over all actuators between two configurations (one term of η4), actuator lengths
    /// l_j = s·(1 + κ·d·f_j) (eq. 51-53). InputError unless both shapes have one entry per section.
    double actuatorStep(const Robot &robot, const Shape &a, const Shape &b);

    /// η1…η6 of `path` (every configuration, start first); η2/η3 use `obstacle` (U_obs per
    /// configuration, evaluated on its 16-samples-per-section backbone as the planners do; +inf on
    /// contact). InputError on an empty path or a configuration without one shape per section.
    PathMeasures measurePath(const Robot &robot, const std::vector<Shape> &path, const ObstaclePotential &obstacle);
} // namespace crplan
