// Teleop mapping YAML (`crplan teleop --mapping M.yaml`); an accepted mapping maps a centred tick
// of as many axes and buttons as it needs.
#include "FuzzInput.hpp"

#include "crplan/teleop/TeleopMapping.hpp"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    crplan::fuzz::accepts(
        [&]
        {
            const crplan::TeleopMapping mapping =
                crplan::parseTeleopMapping(crplan::fuzz::text(data, size), "fuzz.yaml");
            crplan::RawTick tick;
            tick.axes.assign(mapping.input.axesNeeded(), 0.0);
            tick.buttons.assign(mapping.input.buttonsNeeded(), false);
            const crplan::ControlInput input = mapping.input.map(tick);
            if (!std::isfinite(input.stick.x()) || !std::isfinite(input.stick.y()))
                std::abort(); // a checked calibration maps a centred stick to a finite one
        });
    return 0;
}
