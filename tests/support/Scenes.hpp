#pragma once
// Scenes for tests: obstacles around a robot built in code, and the bundled scenes loaded once.
#include "Robots.hpp"

#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace crplan::test
{
    /// `obstacles` around `robot`, with no configurations: for the collision queries.
    inline Scene sceneWith(std::vector<Obstacle> obstacles, Robot robot = octArm())
    {
        Scene scene{"test", std::move(robot)};
        scene.obstacles = std::move(obstacles);
        return scene;
    }

    /// The bundled scene `file` (e.g. "octarm6_pipe.yaml"), loaded on first use and kept for the
    /// rest of the run: for the tests that only read it.
    inline const Scene &bundledScene(const std::string &file)
    {
        static std::map<std::string, Scene> loaded;
        auto it = loaded.find(file);
        if (it == loaded.end())
            it = loaded.emplace(file, loadScene(bundledFile(file))).first;
        return it->second;
    }
} // namespace crplan::test
