#pragma once
// A live joystick or game controller read through SDL2 (docs/teleoperation.md §10), one RawTick per
// control tick. Only built with SDL2 (CRPLAN_HAVE_SDL2).
#include "crplan/io/Interruption.hpp"
#include "crplan/teleop/ControlInput.hpp"

#include <string>

struct _SDL_Joystick;

namespace crplan::cli
{
    /// Opens joystick `index` (SDL's device order) for as long as it lives; SDL's joystick and
    /// event subsystems are initialised for it and shut down after it. InputError naming the index
    /// and the devices found when there is no such joystick.
    class SdlJoystick
    {
    public:
        explicit SdlJoystick(int index);
        ~SdlJoystick();
        SdlJoystick(const SdlJoystick &) = delete;
        SdlJoystick &operator=(const SdlJoystick &) = delete;

        /// The device's state now: every axis (−32768 … 32767), every button, the first hat's bits.
        RawTick read();
        /// The user asked to stop (Ctrl-C or SIGTERM, deferred while the joystick is open, or SDL's
        /// quit event) or the device is gone.
        bool stopRequested();

        const std::string &name() const { return name_; }
        std::size_t axisCount() const;
        std::size_t buttonCount() const;

    private:
        /// crplan's handlers keep SDL from installing its own: a signal ends the session, not the command.
        io::DeferredInterruption deferred_;
        _SDL_Joystick *joystick_{nullptr};
        std::string name_;
    };
} // namespace crplan::cli
