#pragma once
// Reading triangle meshes for `type: mesh` obstacles (STL ASCII or binary, and the other formats
// Assimp imports), in the file's own units and frame.
#include "crplan/scene/Scene.hpp"

#include <string>

namespace crplan
{
    /// Loads every mesh of the file as one triangle soup (node transforms applied, identical
    /// vertices merged). Throws InputError naming the file when it cannot be read, holds no
    /// triangle, or has a non-finite vertex.
    TriangleMesh loadMesh(const std::string &path);
} // namespace crplan
