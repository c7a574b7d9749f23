// `crplan teleop SCENE --input joystick[:N]|FILE [--mapping M.yaml] [--rate HZ] [--mode M] [--duration S]
// [--record IN.csv] [-o TRAJ.csv] [--json | --json-lines] [--headless | --screenshot PNG]`: the teleoperation control loop
// (docs/teleoperation.md). Recorded input runs in simulated time (tick n is at t = n / rate, whatever
// the wall clock says); a live joystick is read once per tick, paced by the wall clock.
#include "CliSupport.hpp"
#include "Commands.hpp"
#include "OptionRanges.hpp"
#include "crplan/teleop/TeleopMapping.hpp"
#include "crplan/teleop/TrajectoryCsv.hpp"

#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/InputBounds.hpp"
#include "crplan/io/OutputFile.hpp"
#include "crplan/io/OutputSet.hpp"
#include "crplan/io/OutputTarget.hpp"
#include "crplan/io/StandardOutput.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/io/InputFile.hpp"
#include "crplan/teleop/CertifiedStepGuard.hpp"
#include "crplan/teleop/RecordedInput.hpp"
#include "crplan/teleop/TeleopController.hpp"
#ifdef CRPLAN_HAVE_SDL2
#include "SdlJoystick.hpp"
#include "TeleopWindow.hpp"
#endif

#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

namespace crplan::cli
{
    namespace
    {
        struct TeleopOptions
        {
            std::string scene;
            std::string input;
            std::string mapping;
            double rate{100.0};
            std::string mode;
            std::string output;
            std::string record;
            std::string screenshot;
            double duration{0.0}; ///< live input: stop after this many seconds; 0: when asked to
            bool headless{false};
            bool jsonLines{false}; ///< each tick's sample as a JSON line on stdout, for a robot driver
            bool json{false};      ///< the summary as JSON on stdout
        };

        /// The next tick's raw input, or none when the input has ended.
        using TickSource = std::function<std::optional<RawTick>()>;

        /// A regular file only, as every input: a device or FIFO could be read forever.
        std::vector<RawTick> recordedTicks(const std::string &path)
        {
            std::istringstream in(io::readInputFile(path, "--input " + path));
            return readRecordedInput(in, path);
        }

        /// "joystick" or "joystick:N" → N (0 by default); none for a file name.
        std::optional<int> joystickIndex(const std::string &input)
        {
            if (input == "joystick")
                return 0;
            const std::string prefix = "joystick:";
            if (input.rfind(prefix, 0) != 0)
                return std::nullopt;
            const std::string digits = input.substr(prefix.size());
            if (digits.empty() || digits.size() > 3 || digits.find_first_not_of("0123456789") != std::string::npos)
                throw InputError("--input " + input + ": expected joystick or joystick:N");
            return std::stoi(digits);
        }

        /// Called after every tick with the controller, the tick's result and its number (from 1).
        using TickObserver = std::function<void(const TeleopController &, const TickResult &, std::size_t)>;

        /// Runs the control loop on `next` until it ends; returns the trajectory CSV.
        std::string controlLoop(const TeleopOptions &o, const Scene &scene, const TeleopMapping &mapping,
                                const TickSource &next, const TickObserver &observe)
        {
            const CollisionWorld world(scene);
            const CertifiedStepGuard guard(sceneCertifier(scene, world, scene.interpolation));
            TeleopController controller(scene.robot, scene.motionMode, scene.start.shape, mapping.settings, &guard);
            const TrajectoryCsv csv(scene.robot);
            std::string text = csv.header();
            SampleStatus status{toString(controller.mode()), sectionRange(0, 1),
                                world.clearance(scene.start.shape.data())};
            text += csv.row(0.0, controller.shape(), status);
            const auto emitLine = [&](double t, const Shape &shape)
            {
                if (o.jsonLines)
                    io::writeStandardOutput(csv.jsonLine(t, shape, status));
            };
            emitLine(0.0, controller.shape());
            std::size_t ticks = 0, refused = 0, clamped = 0;
            while (const std::optional<RawTick> tick = next())
            {
                ControlInput input;
                try
                {
                    input = mapping.input.map(*tick);
                }
                catch (const InputError &e)
                {
                    throw InputError("--input " + o.input + ": tick " + std::to_string(ticks + 1) + ": " + e.what());
                }
                const TickResult result = controller.step(input);
                ++ticks;
                refused += result.refused;
                clamped += result.clamped;
                status = {toString(controller.mode()),
                          sectionRange(controller.active().first, controller.active().count),
                          world.clearance(result.shape.data()), result.clamped, result.refused};
                text += csv.row(double(ticks) / o.rate, result.shape, status);
                emitLine(double(ticks) / o.rate, result.shape);
                if (observe)
                    observe(controller, result, ticks);
            }
            if (o.json)
                io::writeStandardOutput(nlohmann::ordered_json{{"ticks", ticks},
                                                               {"duration_s", double(ticks) / o.rate},
                                                               {"refused", refused},
                                                               {"clamped", clamped},
                                                               {"output", o.output}}
                                            .dump(2) +
                                        "\n");
            else
                (o.jsonLines ? std::cerr : std::cout) << ticks << " ticks (" << double(ticks) / o.rate << " s), " << refused << " refused, " << clamped
                          << " clamped onto the limits" << (o.output.empty() ? "" : ", written to " + o.output) << "\n";
            return text;
        }

        /// Waits until tick n's time on the wall clock (live input, and replays shown in the window).
        class WallClock
        {
        public:
            explicit WallClock(double rate)
                : period_(1.0 / rate)
                , start_(std::chrono::steady_clock::now())
            {
            }
            void waitForTick(std::size_t n) const
            {
                std::this_thread::sleep_until(
                    start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period_ * double(n)));
            }

        private:
            std::chrono::duration<double> period_;
            std::chrono::steady_clock::time_point start_;
        };

        /// Recorded ticks one after the other; paced by `clock` when there is one.
        TickSource recordedSource(const std::vector<RawTick> &ticks, const WallClock *clock)
        {
            auto n = std::make_shared<std::size_t>(0);
            return [&ticks, clock, n]() -> std::optional<RawTick>
            {
                if (*n == ticks.size())
                    return std::nullopt;
                if (clock)
                    clock->waitForTick(*n);
                return ticks[(*n)++];
            };
        }

#ifdef CRPLAN_HAVE_SDL2
        /// The overlay: a warning line when there is one, then the mode, the active sections and the time.
        std::string overlayText(const TeleopController &controller, const TickResult &result, double t)
        {
            const ActiveSections active = controller.active();
            const std::string text = std::string("mode: ") + toString(controller.mode()) + "\nsections " +
                                     sectionRange(active.first, active.count) + "\nt = " + std::to_string(int(t)) +
                                     " s";
            if (result.refused)
                return "REFUSED: obstacle\n" + text;
            if (result.clamped)
                return "AT THE LIMITS\n" + text;
            return text;
        }
#endif

        void run(const TeleopOptions &o)
        {
            if (!std::isfinite(o.duration))
                throw InputError("--duration: must be a finite number of seconds");
            const std::optional<int> joystick = joystickIndex(o.input);
            if (!joystick && !o.record.empty())
                throw InputError("--record: only live joystick input is recorded");
            if (o.headless && !o.screenshot.empty())
                throw InputError("--screenshot: needs the window (drop --headless)");
            const std::pair<const std::string &, const char *> outputs[] = {
                {o.record, "--record"}, {o.output, "--out"}, {o.screenshot, "--screenshot"}};
            for (const auto &[file, option] : outputs)
                if (!file.empty())
                    io::checkOutputTarget(file, option);
            const Scene scene = loadScene(o.scene);
            TeleopMapping mapping = o.mapping.empty() ? TeleopMapping{} : loadTeleopMapping(o.mapping);
            if (!o.mode.empty())
                mapping.settings.mode = parseTeleopMode(o.mode, "--mode");
            const std::vector<RawTick> recorded = joystick ? std::vector<RawTick>{} : recordedTicks(o.input);
#ifdef CRPLAN_HAVE_SDL2
            std::unique_ptr<TeleopWindow> window;
            if (!o.headless)
                window = std::make_unique<TeleopWindow>(scene, 1200, 500);
            std::unique_ptr<SdlJoystick> device;
            if (joystick)
            {
                device = std::make_unique<SdlJoystick>(*joystick);
                std::cerr << "crplan: teleop: " << device->name() << " (" << device->axisCount() << " axes, "
                          << device->buttonCount() << " buttons); Ctrl-C stops\n";
            }
            const WallClock clock(o.rate);
            // About 30 frames per second, whatever the control rate; every refused step is shown.
            const auto frameEvery = std::size_t(std::max(1.0, std::round(o.rate / 30.0)));
            TickObserver observe;
            if (window)
            {
                window->show(scene.start.shape, "start", false);
                observe = [&](const TeleopController &controller, const TickResult &result, std::size_t n)
                {
                    if (n % frameEvery == 0 || n == recorded.size() || result.refused)
                        window->show(result.shape, overlayText(controller, result, double(n) / o.rate),
                                     result.refused || result.clamped);
                };
            }
            std::string recording;
            TickSource source = recordedSource(recorded, window ? &clock : nullptr);
            if (device)
            {
                recording = recordedInputHeader(device->axisCount(), device->buttonCount());
                auto n = std::make_shared<std::size_t>(0);
                source = [&, n]() -> std::optional<RawTick>
                {
                    if ((o.duration > 0.0 && double(*n) >= o.duration * o.rate) || device->stopRequested() ||
                        (window && window->closeRequested()))
                        return std::nullopt;
                    if (*n == bounds::trajectorySamples)
                    {
                        std::cerr << "crplan: teleop: stopped after " << *n
                                  << " ticks, the most one trajectory may have\n";
                        return std::nullopt;
                    }
                    clock.waitForTick((*n)++);
                    RawTick tick = device->read();
                    recording += recordedInputLine(tick);
                    return tick;
                };
            }
            const std::string text = controlLoop(o, scene, mapping, source, observe);
            // A live session cannot be repeated: its recording is kept even if a later output fails.
            if (!o.record.empty())
                io::writeWholeFile(o.record, recording, "--record");
            if (!o.screenshot.empty())
                window->saveScreenshot(o.screenshot);
#else
            if (!o.headless || joystick)
                throw InputError("teleop: this build has no SDL2 (scripts/install-deps.sh installs libsdl2-dev): "
                                 "only recorded input, with --headless");
            const std::string text = controlLoop(o, scene, mapping, recordedSource(recorded, nullptr), {});
#endif
            // After the summary on stdout: if that fails, there is no new file.
            io::OutputSet files;
            if (!o.output.empty())
                files.addBytes(o.output, text, "--out");
            files.commit();
        }
    } // namespace

    void addTeleopCommand(CLI::App &app)
    {
        auto o = std::make_shared<TeleopOptions>();
        CLI::App *cmd = app.add_subcommand("teleop", "drive the arm from recorded joystick input (trajectory CSV)");
        cmd->add_option("scene", o->scene, "scene file (robot, obstacles, start shape)")
            ->required()
            ->check(CLI::ExistingFile);
        cmd->add_option("--input", o->input, "joystick[:N] (SDL device N, default 0) or a recorded input CSV")
            ->required();
        cmd->add_option("--mapping", o->mapping, "mapping YAML (axes, buttons, calibration, modes, steps)")
            ->check(CLI::ExistingFile);
        cmd->add_option("--rate", o->rate, "control ticks per second (simulated time; default 100)")
            ->check(between(bounds::lowestRate, bounds::highestRate));
        cmd->add_option("--mode", o->mode, "starting mode: position, independent or coupled");
        cmd->add_option("-o,--out", o->output, "trajectory CSV of the commanded shapes");
        cmd->add_option("--record", o->record, "live joystick: write its raw input as a recorded input CSV");
        cmd->add_option("--duration", o->duration, "live joystick: stop after this many seconds (default: Ctrl-C)")
            ->check(atLeast(0));
        cmd->add_flag("--headless", o->headless, "no window");
        CLI::Option *jsonLines = cmd->add_flag("--json-lines", o->jsonLines,
                      "print each tick's sample (the trajectory CSV's columns) as a JSON line on stdout");
        cmd->add_flag("--json", o->json, "print the summary as JSON")->excludes(jsonLines);
        cmd->add_option("--screenshot", o->screenshot, "window: write its last frame as a PNG at the end");
        cmd->callback([o] { run(*o); });
    }
} // namespace crplan::cli
