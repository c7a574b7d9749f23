#pragma once
// Inside and outside of a solid mesh by its winding number: the signed solid angles of its
// triangles seen from a point, summed, over 4π (environments/README.md "Meshes").
#include "crplan/scene/Scene.hpp"

#include <Eigen/Core>

namespace crplan::detail
{
    /// The winding number of `mesh` around `local` (a point in the mesh's own coordinates). Off the
    /// surface of a closed mesh it is an integer, constant on each piece of space the surface
    /// bounds: ±1 inside a simple solid (the sign is the triangles' orientation), 0 outside.
    double windingNumber(const TriangleMesh &mesh, const Eigen::Vector3d &local);

    /// `point` (world) lies inside `obstacle`, a solid mesh: its winding number there is non-zero
    /// (|w| ≥ 1/2, robust to rounding). False for a surface mesh and for every other type.
    bool insideSolidMesh(const Obstacle &obstacle, const Eigen::Vector3d &point);
} // namespace crplan::detail
