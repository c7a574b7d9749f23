// The live joystick path of `crplan teleop` (SdlJoystick) driven by SDL's virtual joystick, so that
// the real SDL input code runs without hardware (SDL's dummy video driver, no display needed).
#include "CliRunner.hpp"
#include "Files.hpp"
#include "InputErrors.hpp"

#include <gtest/gtest.h>

#ifdef CRPLAN_HAVE_SDL2
#include "Commands.hpp"
#include "SdlJoystick.hpp"

#include "crplan/io/Interruption.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"
#include "crplan/teleop/TeleopController.hpp"

#include <SDL.h>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <thread>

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

namespace
{
    /// `crplan teleop SCENE --input joystick:N --headless --out OUT --record RECORD` on a virtual
    /// joystick with crplan's handlers installed, as main() installs them: once the command has
    /// opened the joystick, the stick is pushed and Ctrl-C comes a while later. The exit status:
    /// 0 when the command ended normally, 2 when it failed (the reason on stderr).
    int interruptedLiveSession(const std::string &scene, const std::string &out, const std::string &record)
    {
        crplan::io::handleInterruptions();
        const VirtualJoystick device;
        std::thread user(
            [&device]
            {
                for (int wait = 0; !device.handle() && wait < 1000; ++wait)
                    std::this_thread::sleep_for(std::chrono::milliseconds(10));
                SDL_JoystickSetVirtualAxis(device.handle(), 1, 20000);
                std::this_thread::sleep_for(std::chrono::milliseconds(300));
                ::kill(::getpid(), SIGINT);
            });
        CLI::App app;
        crplan::cli::addTeleopCommand(app);
        const std::string input = "joystick:" + std::to_string(device.index());
        const char *argv[] = {"crplan",     "teleop", scene.c_str(), "--input",  input.c_str(),
                              "--headless", "--out",  out.c_str(),   "--record", record.c_str()};
        try
        {
            app.parse(int(std::size(argv)), argv);
        }
        catch (const std::exception &e)
        {
            std::cerr << e.what() << "\n";
            std::_Exit(2); // the user thread may still wait
        }
        user.join();
        return 0;
    }
} // namespace

TEST(SdlJoystick, CtrlCEndsALiveSessionWhoseOutputsAreThenWritten)
{
    // A live session defers the signal while its joystick is open (docs/architecture.md, Signals):
    // Ctrl-C ends the session, not the command, and the trajectory and the recording are written.
    // Without the deferral the signal would end the (forked) child.
    const crplan::test::TempDir dir;
    const std::string scene = crplan::bundledFile("octarm6_pipe.yaml");
    const std::string out = dir.file("live.csv"), record = dir.file("input.csv");
    EXPECT_EXIT(std::exit(interruptedLiveSession(scene, out, record)), testing::ExitedWithCode(0), "");
    EXPECT_EQ(crplan::test::entries(dir.path()), (std::vector<std::string>{"input.csv", "live.csv"}));
    // The recording replays to the session's trajectory: the session's outputs are whole.
    const std::string replay = dir.file("replay.csv");
    const auto r = crplan::test::runCrplan({"teleop", scene, "--input", record, "--headless", "--out", replay});
    ASSERT_EQ(r.exitCode, 0) << r.describe();
    const std::string trajectory = crplan::test::readFile(out);
    EXPECT_EQ(crplan::test::readFile(replay), trajectory);
    EXPECT_GT(std::count(trajectory.begin(), trajectory.end(), '\n'), 3) << trajectory;
}
#else
TEST(SdlJoystick, NeedsSdl2)
{
    GTEST_SKIP() << "built without SDL2";
}
#endif
