#pragma once
// Planning contexts (scene, collision world, OMPL space information) of the bundled scenes.
#include "crplan/base/PlanningContext.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <memory>
#include <string>

namespace crplan::test
{
    /// A fresh context for the bundled scene `file` (e.g. "octarm6_pipe.yaml").
    inline PlanningContextPtr contextFor(const std::string &file)
    {
        return std::make_shared<const PlanningContext>(loadScene(bundledFile(file)));
    }
} // namespace crplan::test
