// `crplan teleop SCENE --input FILE [--mapping M.yaml] [--rate HZ] [--mode M] [--out TRAJ.csv]
// [--headless]`: the teleoperation control loop (docs/teleoperation.md) driven by recorded input,
// in simulated time: tick n is at t = n / rate, whatever the wall clock says.
#include "CliSupport.hpp"
#include "Commands.hpp"
#include "TeleopMapping.hpp"
#include "TrajectoryCsv.hpp"

#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/teleop/RecordedInput.hpp"
#include "crplan/teleop/TeleopController.hpp"

#include <fstream>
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
            bool headless{false};
        };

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

        void run(const TeleopOptions &o)
        {
            if (!(o.rate > 0.0 && std::isfinite(o.rate)))
                throw InputError("--rate: must be a positive number of ticks per second");
            if (o.input.rfind("joystick", 0) == 0)
                throw InputError("--input " + o.input + ": live joysticks are not supported by this build; "
                                 "give a recorded input file");
            if (!o.headless)
                throw InputError("teleop: this build has no live window; run with --headless");
            const Scene scene = loadScene(o.scene);
            TeleopMapping mapping = o.mapping.empty() ? TeleopMapping{} : loadTeleopMapping(o.mapping);
            if (!o.mode.empty())
                mapping.settings.mode = parseTeleopMode(o.mode, "--mode");
            const std::vector<RawTick> ticks = recordedTicks(o.input);

            const CollisionWorld world(scene);
            const CollisionGuard guard(world);
            TeleopController controller(scene.robot, scene.motionMode, scene.start.shape, mapping.settings, &guard);
            const TrajectoryCsv csv(scene.robot);
            std::string text = csv.header();
            SampleStatus status{toString(controller.mode()), sectionRange(0, 1), world.clearance(scene.start.shape.data())};
            text += csv.row(0.0, controller.shape(), status);
            std::size_t refused = 0, clamped = 0;
            for (std::size_t n = 0; n < ticks.size(); ++n)
            {
                ControlInput input;
                try
                {
                    input = mapping.input.map(ticks[n]);
                }
                catch (const InputError &e)
                {
                    throw InputError("--input " + o.input + ": tick " + std::to_string(n + 1) + ": " + e.what());
                }
                const TickResult result = controller.step(input);
                refused += result.refused;
                clamped += result.clamped;
                status = {toString(controller.mode()), sectionRange(controller.active().first, controller.active().count),
                          world.clearance(result.shape.data()), result.clamped, result.refused};
                text += csv.row(double(n + 1) / o.rate, result.shape, status);
            }
            if (!o.output.empty())
                writeAtomically(o.output, text);
            std::cout << ticks.size() << " ticks (" << double(ticks.size()) / o.rate << " s), " << refused
                      << " refused, " << clamped << " clamped onto the limits"
                      << (o.output.empty() ? "" : ", written to " + o.output) << "\n";
        }
    } // namespace

    void addTeleopCommand(CLI::App &app)
    {
        auto o = std::make_shared<TeleopOptions>();
        CLI::App *cmd = app.add_subcommand("teleop", "drive the arm from recorded joystick input (trajectory CSV)");
        cmd->add_option("scene", o->scene, "scene file (robot, obstacles, start shape)")->required()->check(CLI::ExistingFile);
        cmd->add_option("--input", o->input, "recorded input CSV (axis0,…,button0,…,hat)")->required();
        cmd->add_option("--mapping", o->mapping, "mapping YAML (axes, buttons, calibration, modes, steps)")
            ->check(CLI::ExistingFile);
        cmd->add_option("--rate", o->rate, "control ticks per second (simulated time; default 100)");
        cmd->add_option("--mode", o->mode, "starting mode: position, independent or coupled");
        cmd->add_option("--out", o->output, "trajectory CSV of the commanded shapes");
        cmd->add_flag("--headless", o->headless, "no window");
        cmd->callback([o] { run(*o); });
    }
} // namespace crplan::cli
