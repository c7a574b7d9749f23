#include "SdlJoystick.hpp"

#include "crplan/core/Error.hpp"

#include <SDL.h>

namespace crplan::cli
{
    SdlJoystick::SdlJoystick(int index)
    {
        // SDL would otherwise wait for a window's focus before reporting joystick events.
        SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
        if (SDL_InitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_EVENTS) != 0)
            throw InputError(std::string("joystick: SDL cannot start its joystick subsystem: ") + SDL_GetError());
        const int count = SDL_NumJoysticks();
        if (index < 0 || index >= count)
        {
            SDL_QuitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_EVENTS);
            throw InputError("--input joystick:" + std::to_string(index) + ": no such joystick (" +
                             std::to_string(count < 0 ? 0 : count) + " found)");
        }
        joystick_ = SDL_JoystickOpen(index);
        if (!joystick_)
        {
            const std::string error = SDL_GetError();
            SDL_QuitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_EVENTS);
            throw InputError("--input joystick:" + std::to_string(index) + ": cannot open it: " + error);
        }
        const char *name = SDL_JoystickName(joystick_);
        name_ = name ? name : "unnamed joystick";
    }

    SdlJoystick::~SdlJoystick()
    {
        SDL_JoystickClose(joystick_);
        SDL_QuitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_EVENTS);
    }

    RawTick SdlJoystick::read()
    {
        SDL_JoystickUpdate();
        RawTick tick;
        for (int a = 0; a < SDL_JoystickNumAxes(joystick_); ++a)
            tick.axes.push_back(SDL_JoystickGetAxis(joystick_, a));
        for (int b = 0; b < SDL_JoystickNumButtons(joystick_); ++b)
            tick.buttons.push_back(SDL_JoystickGetButton(joystick_, b) != 0);
        tick.hatBits = SDL_JoystickNumHats(joystick_) > 0 ? SDL_JoystickGetHat(joystick_, 0) : 0;
        return tick;
    }

    bool SdlJoystick::stopRequested()
    {
        SDL_PumpEvents();
        return io::pendingInterruption() != 0 || SDL_HasEvent(SDL_QUIT) == SDL_TRUE ||
               SDL_JoystickGetAttached(joystick_) == SDL_FALSE;
    }

    std::size_t SdlJoystick::axisCount() const
    {
        return std::size_t(std::max(SDL_JoystickNumAxes(joystick_), 0));
    }

    std::size_t SdlJoystick::buttonCount() const
    {
        return std::size_t(std::max(SDL_JoystickNumButtons(joystick_), 0));
    }
} // namespace crplan::cli
