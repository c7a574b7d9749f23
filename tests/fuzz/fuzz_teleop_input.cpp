// Recorded joystick input (`crplan teleop --input FILE`), each accepted tick mapped as the control
// loop maps it with the default mapping.
#include "FuzzInput.hpp"

#include "crplan/teleop/ControlInput.hpp"
#include "crplan/teleop/RecordedInput.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const crplan::InputMapping mapping;
    std::istringstream in(crplan::fuzz::text(data, size));
    std::vector<crplan::RawTick> ticks;
    if (!crplan::fuzz::accepts([&] { ticks = crplan::readRecordedInput(in, "fuzz.csv"); }))
        return 0;
    for (const crplan::RawTick &tick : ticks)
    {
        // readRecordedInput promises finite axes and a hat of 0-15.
        for (const double axis : tick.axes)
            if (!std::isfinite(axis))
                std::abort();
        if (tick.hatBits < 0 || tick.hatBits > 15)
            std::abort();
        crplan::fuzz::accepts([&] { mapping.map(tick); });
    }
    return 0;
}
