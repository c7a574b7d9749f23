#pragma once
// The joystick mapping file of `crplan teleop --mapping` (docs/teleoperation.md §10): which axes and
// buttons mean what, their calibration, the mounting, the hat's modes and the step sizes.
#include "crplan/teleop/ControlInput.hpp"
#include "crplan/teleop/TeleopController.hpp"

#include <string>

namespace crplan
{
    struct TeleopMapping
    {
        InputMapping input;
        TeleopSettings settings;
    };

    /// Every key is optional and defaults to InputMapping's and TeleopSettings' defaults.
    /// InputError naming the file, the key and the value for unknown keys or bad values.
    TeleopMapping loadTeleopMapping(const std::string &path);

    /// As loadTeleopMapping, from the file's `text`; errors name it `name` as they would the file.
    TeleopMapping parseTeleopMapping(const std::string &text, const std::string &name);
} // namespace crplan
