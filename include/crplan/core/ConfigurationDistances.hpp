#pragma once
// Distances between two configurations of one robot: the goal test's end-point distance sum
// (docs/planners.md §1, the thesis' eq. 50 form) and the per-motion terms of the path measures
// η1 and η4 (docs/path-measures.md, eq. 63 and 66).
#include "crplan/core/Kinematics.hpp"
#include "crplan/core/Robot.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace crplan
{
    /// Σ_i ‖a_i − b_i‖ over n end-points, summed in order.
    double endpointDistanceSum(const Eigen::Vector3d *a, const Eigen::Vector3d *b, std::size_t n);

    /// ‖ΔQ^XYZ‖ between two configurations (one term of η1, eq. 63): the Euclidean norm of the
    /// change of all section end-points taken as one 3n-vector. InputError unless both shapes have
    /// one entry per section.
    double workspaceStep(const Robot &robot, const Shape &a, const Shape &b);

    /// Σ_j |Δl_j| over all actuators between two configurations (one term of η4), actuator lengths
    /// l_j = s·(1 + κ·d·f_j) (eq. 51-53). InputError unless both shapes have one entry per section.
    double actuatorStep(const Robot &robot, const Shape &a, const Shape &b);
} // namespace crplan
