#pragma once
// Reading robots from YAML: `name`, `sections: [{l_min, l_max, d, dead_length, radius}, …]`.
#include "crplan/Robot.hpp"
#include "crplan/YamlFields.hpp"

#include <string>

namespace crplan
{
    /// Loads a robot file; throws InputError naming the file and the field on any problem.
    Robot loadRobot(const std::string &path);

    /// Parses a robot mapping (a file's root or a scene's inline `robot:`).
    Robot parseRobot(const yaml::Field &field);
}  // namespace crplan
