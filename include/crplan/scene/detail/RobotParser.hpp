#pragma once
// The robot mapping of a robot file's root or a scene's inline `robot:` (environments/README.md).
#include "crplan/core/Robot.hpp"
#include "crplan/io/YamlFields.hpp"

namespace crplan::detail
{
    /// Throws InputError naming the file and the field on any problem.
    Robot parseRobot(const yaml::Field &field);
}  // namespace crplan::detail
