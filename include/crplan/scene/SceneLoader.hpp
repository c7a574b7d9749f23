#pragma once
// Reading scene files (format: environments/README.md). The loader validates everything a file
// can get wrong on its own; contact between the arm and the obstacles needs a collision engine
// and is checked afterwards with requireCollisionFree().
#include "crplan/scene/Scene.hpp"

#include <functional>
#include <string>

namespace crplan
{
    /// Loads and validates a scene: unknown keys, types, NaN, non-positive sizes, zero axes,
    /// missing or empty mesh and map files, row counts, IK failures, Jones-limit violations and
    /// non-planar configurations of planar_yz scenes all throw InputError naming the file, the
    /// key path and the value. Relative paths resolve against the scene file's directory.
    Scene loadScene(const std::string &path);

    /// As loadScene, from a scene description in `text` (YAML, or JSON, which is YAML too): errors
    /// name `name` where they would name the file, and relative paths resolve against `directory`.
    Scene parseScene(const std::string &text, const std::string &name, const std::string &directory);

    /// True when the arm in `shape` touches an obstacle or comes within the scene's safety margin.
    using CollisionTest = std::function<bool(const Shape &shape)>;

    /// The collision half of scene validation: throws InputError naming the scene file and the
    /// configuration ("start", "waypoints[i]" or "goal") for which `inCollision` holds (and the
    /// safety margin when it is > 0).
    void requireCollisionFree(const Scene &scene, const CollisionTest &inCollision);
} // namespace crplan
