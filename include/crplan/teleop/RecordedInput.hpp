#pragma once
// Recorded joystick input (docs/teleoperation.md §10): CSV, one line per control tick with every
// axis, every button and the hat, for replay and tests.
#include "crplan/teleop/ControlInput.hpp"

#include <istream>
#include <string>
#include <vector>

namespace crplan
{
    /// Header `axis0,…,axis{A−1},button0,…,button{B−1},hat`, then per tick the raw axis values,
    /// buttons as 0 or 1 and the hat as SDL's bits (0-15). Lines starting with '#' are comments.
    /// InputError naming `source`, the line and the column for anything else.
    std::vector<RawTick> readRecordedInput(std::istream &in, const std::string &source);

    std::string recordedInputHeader(std::size_t axes, std::size_t buttons);
    /// One line in the format readRecordedInput reads; axes with up to 10 significant digits.
    std::string recordedInputLine(const RawTick &tick);
} // namespace crplan
