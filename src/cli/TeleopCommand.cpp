// `crplan teleop SCENE --input joystick[:N]|FILE [--mapping M.yaml] [--rate HZ] [--mode M] [--duration S]
// [--record IN.csv] [--out TRAJ.csv] [--headless]`: the teleoperation control loop
// (docs/teleoperation.md). Recorded input runs in simulated time (tick n is at t = n / rate, whatever
// the wall clock says); a live joystick is read once per tick, paced by the wall clock.
#include "CliSupport.hpp"
#include "Commands.hpp"
#include "TeleopMapping.hpp"
#include "TrajectoryCsv.hpp"

#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/teleop/RecordedInput.hpp"
#include "crplan/teleop/TeleopController.hpp"
#ifdef CRPLAN_HAVE_SDL2
#include "SdlJoystick.hpp"
#endif

#include <chrono>
#include <fstream>
#include <functional>
#include <thread>
#include <iostream>
#include <memory>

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
            double duration{0.0}; ///< live input: stop after this many seconds; 0: when asked to
            bool headless{false};
        };

        /// The next tick's raw input, or none when the input has ended.
        using TickSource = std::function<std::optional<RawTick>()>;

        /// Refuses every step that would bring the arm's body into contact with an obstacle
        /// (docs/teleoperation.md §9).
        class CollisionGuard : public StepGuard
        {
        public:
            explicit CollisionGuard(const CollisionWorld &world) : world_(world) {}
            bool accepts(const Shape &shape) const override { return !world_.inCollision(shape.data()); }

        private:
            const CollisionWorld &world_;
        };

        std::vector<RawTick> recordedTicks(const std::string &path)
        {
            std::ifstream in(path);
            if (!in)
                throw InputError("--input " + path + ": cannot read");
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

        /// Runs the control loop on `next` until it ends; returns the trajectory CSV.
        std::string controlLoop(const TeleopOptions &o, const Scene &scene, const TeleopMapping &mapping,
                                const TickSource &next)
        {
            const CollisionWorld world(scene);
            const CollisionGuard guard(world);
            TeleopController controller(scene.robot, scene.motionMode, scene.start.shape, mapping.settings, &guard);
            const TrajectoryCsv csv(scene.robot);
            std::string text = csv.header();
            SampleStatus status{toString(controller.mode()), sectionRange(0, 1),
                                world.clearance(scene.start.shape.data())};
            text += csv.row(0.0, controller.shape(), status);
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
            }
            std::cout << ticks << " ticks (" << double(ticks) / o.rate << " s), " << refused << " refused, "
                      << clamped << " clamped onto the limits" << (o.output.empty() ? "" : ", written to " + o.output)
                      << "\n";
            return text;
        }

        /// Recorded ticks one after the other, as fast as they can be computed.
        std::string replay(const TeleopOptions &o, const Scene &scene, const TeleopMapping &mapping)
        {
            const std::vector<RawTick> ticks = recordedTicks(o.input);
            std::size_t n = 0;
            return controlLoop(o, scene, mapping,
                               [&]() -> std::optional<RawTick>
                               {
                                   if (n == ticks.size())
                                       return std::nullopt;
                                   return ticks[n++];
                               });
        }

        /// A live joystick read once per tick at the wall clock's rate, until --duration or Ctrl-C;
        /// --record keeps every raw tick.
        std::string drive(const TeleopOptions &o, const Scene &scene, const TeleopMapping &mapping, int index)
        {
#ifdef CRPLAN_HAVE_SDL2
            SdlJoystick joystick(index);
            std::cerr << "crplan: teleop: " << joystick.name() << " (" << joystick.axisCount() << " axes, "
                      << joystick.buttonCount() << " buttons); Ctrl-C stops\n";
            std::string recording = recordedInputHeader(joystick.axisCount(), joystick.buttonCount());
            const auto period = std::chrono::duration<double>(1.0 / o.rate);
            const auto start = std::chrono::steady_clock::now();
            std::size_t n = 0;
            const std::string text =
                controlLoop(o, scene, mapping,
                            [&]() -> std::optional<RawTick>
                            {
                                if ((o.duration > 0.0 && double(n) >= o.duration * o.rate) || joystick.stopRequested())
                                    return std::nullopt;
                                std::this_thread::sleep_until(
                                    start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period * n));
                                ++n;
                                RawTick tick = joystick.read();
                                recording += recordedInputLine(tick);
                                return tick;
                            });
            if (!o.record.empty())
                writeAtomically(o.record, recording);
            return text;
#else
            (void)o, (void)scene, (void)mapping, (void)index;
            throw InputError("--input joystick: this build has no SDL2 (scripts/install-deps.sh installs libsdl2-dev)");
#endif
        }

        void run(const TeleopOptions &o)
        {
            if (!(o.rate > 0.0 && std::isfinite(o.rate)))
                throw InputError("--rate: must be a positive number of ticks per second");
            if (!(o.duration >= 0.0 && std::isfinite(o.duration)))
                throw InputError("--duration: must be a number of seconds >= 0");
            if (!o.headless)
                throw InputError("teleop: this build has no live window; run with --headless");
            const std::optional<int> joystick = joystickIndex(o.input);
            if (!joystick && !o.record.empty())
                throw InputError("--record: only live joystick input is recorded");
            const Scene scene = loadScene(o.scene);
            TeleopMapping mapping = o.mapping.empty() ? TeleopMapping{} : loadTeleopMapping(o.mapping);
            if (!o.mode.empty())
                mapping.settings.mode = parseTeleopMode(o.mode, "--mode");
            const std::string text = joystick ? drive(o, scene, mapping, *joystick) : replay(o, scene, mapping);
            if (!o.output.empty())
                writeAtomically(o.output, text);
        }
    } // namespace

    void addTeleopCommand(CLI::App &app)
    {
        auto o = std::make_shared<TeleopOptions>();
        CLI::App *cmd = app.add_subcommand("teleop", "drive the arm from recorded joystick input (trajectory CSV)");
        cmd->add_option("scene", o->scene, "scene file (robot, obstacles, start shape)")->required()->check(CLI::ExistingFile);
        cmd->add_option("--input", o->input, "joystick[:N] (SDL device N, default 0) or a recorded input CSV")
            ->required();
        cmd->add_option("--mapping", o->mapping, "mapping YAML (axes, buttons, calibration, modes, steps)")
            ->check(CLI::ExistingFile);
        cmd->add_option("--rate", o->rate, "control ticks per second (simulated time; default 100)");
        cmd->add_option("--mode", o->mode, "starting mode: position, independent or coupled");
        cmd->add_option("--out", o->output, "trajectory CSV of the commanded shapes");
        cmd->add_option("--record", o->record, "live joystick: write its raw input as a recorded input CSV");
        cmd->add_option("--duration", o->duration, "live joystick: stop after this many seconds (default: Ctrl-C)");
        cmd->add_flag("--headless", o->headless, "no window");
        cmd->callback([o] { run(*o); });
    }
} // namespace crplan::cli
