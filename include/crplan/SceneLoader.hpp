#pragma once
// Reading scene files. (Declaration only: the loader is being written on the scene branch.)
#include "crplan/Scene.hpp"

#include <string>

namespace crplan
{
    Scene loadScene(const std::string &path);
} // namespace crplan
