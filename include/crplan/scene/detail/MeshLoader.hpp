#pragma once
// Reading triangle meshes for `type: mesh` obstacles (STL ASCII or binary, and the other formats
// Assimp imports), in the file's own units and frame.
#include "crplan/scene/Scene.hpp"

#include <string>

namespace crplan::detail
{
    /// Loads every mesh of the file as one triangle soup (node transforms applied) with vertices at
    /// the same position welded into one (STL repeats each vertex per facet, and Assimp joins only
    /// vertices whose normals agree too), so that neighbouring triangles share their edges; `closed`
    /// is set when closedSurfaceDefect finds none. Throws InputError naming the file when it cannot
    /// be read, holds no triangle, or has a non-finite vertex.
    TriangleMesh loadMesh(const std::string &path);

    /// Why `mesh` bounds no volume, or "" when it is closed: every edge borders exactly two
    /// triangles, and they run it in opposite directions (edge-manifold and consistently oriented,
    /// so the surface has an inside on which the winding number is a non-zero integer). Vertices
    /// are compared by index (weld first); triangles with a repeated index bound nothing and are
    /// skipped, and a mesh with no other triangle is open. The text names the first offending edge.
    std::string closedSurfaceDefect(const TriangleMesh &mesh);
} // namespace crplan::detail
