#include "crplan/teleop/ControlInput.hpp"

#include "crplan/core/Error.hpp"

#include <algorithm>
#include <string>

namespace crplan
{
    const char *toString(HatDirection direction)
    {
        static const char *const names[] = {"centred", "up",        "up-right", "right",  "down-right",
                                            "down",    "down-left", "left",     "up-left"};
        return names[static_cast<int>(direction)];
    }

    HatDirection hatFromBits(int bits)
    {
        const int vertical = ((bits & 1) ? 1 : 0) - ((bits & 4) ? 1 : 0);
        const int horizontal = ((bits & 2) ? 1 : 0) - ((bits & 8) ? 1 : 0);
        // Indexed by (vertical + 1, horizontal + 1).
        static const HatDirection table[3][3] = {{HatDirection::DownLeft, HatDirection::Down, HatDirection::DownRight},
                                                 {HatDirection::Left, HatDirection::Centred, HatDirection::Right},
                                                 {HatDirection::UpLeft, HatDirection::Up, HatDirection::UpRight}};
        return table[vertical + 1][horizontal + 1];
    }

    namespace
    {
        double axis(const RawTick &tick, int index)
        {
            if (index < 0 || std::size_t(index) >= tick.axes.size())
                throw InputError("input: axis " + std::to_string(index) + " is mapped but the tick has " +
                                 std::to_string(tick.axes.size()) + " axes");
            return tick.axes[std::size_t(index)];
        }

        bool button(const RawTick &tick, int index)
        {
            if (index < 0 || std::size_t(index) >= tick.buttons.size())
                throw InputError("input: button " + std::to_string(index) + " is mapped but the tick has " +
                                 std::to_string(tick.buttons.size()) + " buttons");
            return tick.buttons[std::size_t(index)];
        }
    } // namespace

    ControlInput InputMapping::map(const RawTick &tick) const
    {
        ControlInput input;
        const Eigen::Vector2d stick(normaliseAxis(axis(tick, stickX), xCalibration),
                                    normaliseAxis(axis(tick, stickY), yCalibration));
        input.stick = mounting.apply(stick);
        if (throttle >= 0)
            input.throttle = normaliseThrottle(axis(tick, throttle), throttleCalibration);
        for (std::size_t b = 0; b < selectionButtons.size(); ++b)
            input.selection[b] = button(tick, selectionButtons[b]);
        input.modeHeld = button(tick, modeButton);
        input.hat = hatFromBits(tick.hatBits);
        return input;
    }

    std::size_t InputMapping::axesNeeded() const
    {
        return std::size_t(std::max({stickX, stickY, throttle}) + 1);
    }

    std::size_t InputMapping::buttonsNeeded() const
    {
        return std::size_t(std::max(modeButton, *std::max_element(selectionButtons.begin(), selectionButtons.end())) +
                           1);
    }
} // namespace crplan
