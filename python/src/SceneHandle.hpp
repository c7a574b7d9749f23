#pragma once
// What a Python Scene holds: the loaded scene and the collision world built from it once.
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/scene/Scene.hpp"

#include <memory>

namespace crplan::python
{
    struct SceneHandle
    {
        std::shared_ptr<const Scene> scene;
        std::shared_ptr<const CollisionWorld> world;
    };
} // namespace crplan::python
