#pragma once
// Reading robots from YAML: `name`, `sections: [{l_min, l_max, d, dead_length, radius}, …]`.
#include "crplan/core/Robot.hpp"

#include <string>

namespace crplan
{
    /// Loads a robot file; throws InputError naming the file and the field on any problem.
    Robot loadRobot(const std::string &path);
}  // namespace crplan
