// `crplan trajectory PATH.json --scene SCENE [--interpolation actuator|bending] --rate HZ
// --max-actuator-speed V [--max-actuator-accel A] -o TRAJ.csv`: a planned path densified and timed
// for hardware (docs/trajectories.md), the motion between every two samples certified (the scene's
// motion model, docs/motion-model.md) before anything is written.
#include "CliSupport.hpp"
#include "Commands.hpp"
#include "OptionRanges.hpp"
#include "crplan/experiment/PathFile.hpp"
#include "crplan/teleop/TrajectoryCsv.hpp"

#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/InputBounds.hpp"
#include "crplan/io/OutputSet.hpp"
#include "crplan/io/OutputTarget.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/teleop/ActuatorTrajectory.hpp"

#include <iostream>
#include <memory>
#include <sstream>

namespace crplan::cli
{
    namespace
    {
        struct TrajectoryOptions
        {
            std::string path;
            std::string scene;
            std::string interpolation; ///< empty: the scene's motion model
            double rate{0.0};
            double maxSpeed{0.0};
            double maxAccel{0.0}; ///< 0: none given
            std::string output;
            bool json{false};
        };

        /// Why the motion from sample `from` to sample `to` may not be sent to the arm, or empty
        /// when it is certified (docs/motion-model.md §4).
        std::string motionProblem(const Robot &robot, const CollisionWorld &world, const MotionCertifier &certifier,
                                  const Shape &from, const Shape &to)
        {
            if (certifier.certifies(from.data(), to.data()))
                return {};
            const auto limits = limitReport(robot, to);
            for (std::size_t i = 0; i < limits.size(); ++i)
                if (!limits[i].within)
                    return "section " + std::to_string(i + 1) + ": " + limits[i].describe();
            if (world.inCollision(to.data()))
                return "the arm touches an obstacle or comes within the safety margin";
            return "the motion from the previous sample comes within the safety margin";
        }

        /// --interpolation, else the model the path was certified in, else the scene's; a path
        /// certified in one model is not executed in the other (docs/motion-model.md §1).
        ShapeInterpolation motionModel(const TrajectoryOptions &o, const Scene &scene)
        {
            const std::optional<ShapeInterpolation> certified = readPathInterpolation(o.path);
            if (o.interpolation.empty())
                return certified.value_or(scene.interpolation);
            const ShapeInterpolation chosen = parseShapeInterpolation(o.interpolation, "--interpolation");
            if (certified && *certified != chosen)
                throw InputError("--interpolation " + o.interpolation + ": the path " + o.path +
                                 " was planned and certified with " + toString(*certified) + " motions");
            return chosen;
        }

        void run(const TrajectoryOptions &o, bool accelGiven)
        {
            io::checkOutputTarget(o.output, "-o");
            const Scene scene = loadScene(o.scene);
            const std::vector<Shape> path = readPathFile(scene.robot, o.path);
            const ShapeInterpolation interpolation = motionModel(o, scene);
            const std::optional<double> accel = accelGiven ? std::optional<double>(o.maxAccel) : std::nullopt;
            const auto samples =
                timeParameterise(scene.robot, scene.motionMode, path, interpolation, {o.rate, o.maxSpeed, accel});
            const CollisionWorld world(scene);
            const MotionCertifier certifier = sceneCertifier(scene, world, interpolation);
            const TrajectoryCsv csv(scene.robot);
            std::string text = csv.header();
            const SampleStatus base{"trajectory", sectionRange(0, scene.robot.size())};
            for (std::size_t k = 0; k < samples.size(); ++k)
            {
                const TimedShape &sample = samples[k];
                const std::string problem =
                    motionProblem(scene.robot, world, certifier, samples[k == 0 ? 0 : k - 1].shape, sample.shape);
                if (!problem.empty())
                {
                    std::ostringstream message;
                    message << "crplan: trajectory: segment " << sample.segment << " (path states " << sample.segment
                            << " to " << sample.segment + 1 << ") fails at t = " << sample.t << " s: " << problem
                            << "; nothing written\n";
                    std::cerr << message.str();
                    throw ExitCode{1};
                }
                SampleStatus status = base;
                status.clearance = world.clearance(sample.shape.data());
                text += csv.row(sample.t, sample.shape, status);
            }
            std::ostringstream summary;
            summary << samples.size() << " samples, " << samples.back().t << " s, written to " << o.output << "\n";
            io::OutputSet files;
            files.addBytes(o.output, text, "-o");
            files.commit(report(o.json, {{"samples", samples.size()}, {"duration_s", samples.back().t}, {"output", o.output}},
                                summary.str()));
        }
    } // namespace

    void addTrajectoryCommand(CLI::App &app)
    {
        auto o = std::make_shared<TrajectoryOptions>();
        CLI::App *cmd = app.add_subcommand("trajectory", "densify and time a planned path for the actuators (CSV)");
        cmd->add_option("path", o->path, "path file of crplan plan --out")->required();
        cmd->add_option("--scene", o->scene, "the scene the path was planned in")->required()->check(CLI::ExistingFile);
        cmd->add_option("--interpolation", o->interpolation,
                        "the motion between samples: actuator or bending (default: the path file's, else the "
                        "scene's motion model)");
        cmd->add_option("--rate", o->rate, "samples per second")
            ->required()
            ->check(between(bounds::lowestRate, bounds::highestRate));
        cmd->add_option("--max-actuator-speed", o->maxSpeed, "cm/s, every actuator")->required()->check(positive());
        CLI::Option *accel =
            cmd->add_option("--max-actuator-accel", o->maxAccel, "cm/s^2, every actuator")->check(positive());
        cmd->add_option("-o,--out", o->output, "trajectory CSV")->required();
        cmd->add_flag("--json", o->json, "print the summary as JSON");
        cmd->callback([o, accel] { run(*o, accel->count() > 0); });
    }
} // namespace crplan::cli
