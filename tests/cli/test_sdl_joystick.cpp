// The live joystick path of `crplan teleop` (SdlJoystick) driven by SDL's virtual joystick, so that
// the real SDL input code runs without hardware (SDL's dummy video driver, no display needed).
#include "InputErrors.hpp"

#include <gtest/gtest.h>

#ifdef CRPLAN_HAVE_SDL2
#include "SdlJoystick.hpp"

#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"
#include "crplan/teleop/TeleopController.hpp"

#include <SDL.h>

#include <cstdlib>

namespace
{
    /// SDL's joystick subsystem with one virtual joystick of 3 axes, 5 buttons and a hat attached.
    class VirtualJoystick
    {
    public:
        VirtualJoystick()
        {
            setenv("SDL_VIDEODRIVER", "dummy", 1);
            if (SDL_InitSubSystem(SDL_INIT_JOYSTICK) != 0)
                throw std::runtime_error(SDL_GetError());
            index_ = SDL_JoystickAttachVirtual(SDL_JOYSTICK_TYPE_GAMECONTROLLER, 3, 5, 1);
            if (index_ < 0)
                throw std::runtime_error(SDL_GetError());
        }

        ~VirtualJoystick()
        {
            SDL_JoystickDetachVirtual(index_);
            SDL_QuitSubSystem(SDL_INIT_JOYSTICK);
        }

        int index() const { return index_; }
        /// The device as the reader opened it (SDL hands out one object per device).
        SDL_Joystick *handle() const { return SDL_JoystickFromInstanceID(SDL_JoystickGetDeviceInstanceID(index_)); }

    private:
        int index_{-1};
    };
} // namespace

TEST(SdlJoystick, ReadsEveryAxisButtonAndTheHatOfAVirtualJoystick)
{
    const VirtualJoystick device;
    crplan::cli::SdlJoystick joystick(device.index());
    EXPECT_EQ(joystick.axisCount(), 3u);
    EXPECT_EQ(joystick.buttonCount(), 5u);
    SDL_Joystick *handle = device.handle();
    ASSERT_NE(handle, nullptr);
    ASSERT_EQ(SDL_JoystickSetVirtualAxis(handle, 0, 16000), 0);
    ASSERT_EQ(SDL_JoystickSetVirtualAxis(handle, 1, -32768), 0);
    ASSERT_EQ(SDL_JoystickSetVirtualAxis(handle, 2, 0), 0);
    ASSERT_EQ(SDL_JoystickSetVirtualButton(handle, 2, SDL_PRESSED), 0);
    ASSERT_EQ(SDL_JoystickSetVirtualHat(handle, 0, SDL_HAT_RIGHT | SDL_HAT_UP), 0);
    const crplan::RawTick tick = joystick.read();
    EXPECT_EQ(tick.axes, (std::vector<double>{16000.0, -32768.0, 0.0}));
    EXPECT_EQ(tick.buttons, (std::vector<bool>{false, false, true, false, false}));
    EXPECT_EQ(crplan::hatFromBits(tick.hatBits), crplan::HatDirection::UpRight);
    EXPECT_FALSE(joystick.stopRequested());
}

TEST(SdlJoystick, StickPushedOnTheVirtualJoystickBendsTheArm)
{
    const VirtualJoystick device;
    crplan::cli::SdlJoystick joystick(device.index());
    const crplan::Robot robot = crplan::loadRobot(crplan::bundledFile("robots/octarm6.yaml"));
    crplan::TeleopController controller(robot, crplan::MotionMode::Spatial,
                                        {{30.0, 0.0, 0.0}, {30.0, 0.0, 0.0}, {35.0, 0.0, 0.0}});
    const crplan::InputMapping mapping;
    ASSERT_EQ(SDL_JoystickSetVirtualAxis(device.handle(), 1, 32767), 0);
    for (int n = 0; n < 30; ++n)
        controller.step(mapping.map(joystick.read()));
    // Coupled velocity: 30 ticks of δ = 0.0005 per tick at the axis' eq. 1 reading of 32767 (raw range
    // 65535, dead zone 2000); κ_max there is 1/45.
    const double y = (32767.0 - 2000.0) / (32767.5 - 2000.0);
    EXPECT_NEAR(controller.shape()[0].kappa, 30 * 0.0005 * y, 1e-15);
    EXPECT_NEAR(controller.shape()[0].phi, M_PI / 2.0, 1e-12);
}

TEST(SdlJoystick, MissingDeviceIsAnInputError)
{
    const VirtualJoystick device;
    crplan::test::expectInputError([] { crplan::cli::SdlJoystick joystick(99); }, {"joystick:99", "no such joystick"});
}
#else
TEST(SdlJoystick, NeedsSdl2)
{
    GTEST_SKIP() << "built without SDL2";
}
#endif
