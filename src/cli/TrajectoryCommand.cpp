// `crplan trajectory PATH.json --scene SCENE [--interpolation actuator|bending] --rate HZ
// --max-actuator-speed V [--max-actuator-accel A] -o TRAJ.csv`: a planned path densified and timed
// for hardware (docs/trajectories.md), every sample re-validated before anything is written.
#include "CliSupport.hpp"
#include "Commands.hpp"
#include "PathFile.hpp"
#include "TrajectoryCsv.hpp"

#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/io/OutputFile.hpp"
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
            std::string interpolation{"actuator"};
            double rate{0.0};
            double maxSpeed{0.0};
            double maxAccel{0.0}; ///< 0: none given
            std::string output;
        };

        /// Why a sample may not be sent to the arm, or empty when it may.
        std::string sampleProblem(const Robot &robot, const CollisionWorld &world, const Shape &shape)
        {
            const auto limits = limitReport(robot, shape);
            for (std::size_t i = 0; i < limits.size(); ++i)
                if (!limits[i].within)
                    return "section " + std::to_string(i + 1) + ": " + limits[i].describe();
            if (world.inCollision(shape.data()))
                return "the arm touches an obstacle";
            return {};
        }

        void run(const TrajectoryOptions &o, bool accelGiven)
        {
            io::checkOutputTarget(o.output, "-o");
            const Scene scene = loadScene(o.scene);
            const std::vector<Shape> path = readPathFile(scene.robot, o.path);
            const ShapeInterpolation interpolation = parseShapeInterpolation(o.interpolation, "--interpolation");
            const std::optional<double> accel = accelGiven ? std::optional<double>(o.maxAccel) : std::nullopt;
            const auto samples =
                timeParameterise(scene.robot, scene.motionMode, path, interpolation, {o.rate, o.maxSpeed, accel});
            const CollisionWorld world(scene);
            const TrajectoryCsv csv(scene.robot);
            std::string text = csv.header();
            const SampleStatus base{"trajectory", sectionRange(0, scene.robot.size())};
            for (const TimedShape &sample : samples)
            {
                const std::string problem = sampleProblem(scene.robot, world, sample.shape);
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
            io::writeWholeFile(o.output, text, "-o");
            std::ostringstream report;
            report << samples.size() << " samples, " << samples.back().t << " s, written to " << o.output << "\n";
            emit(false, {}, report.str());
        }
    } // namespace

    void addTrajectoryCommand(CLI::App &app)
    {
        auto o = std::make_shared<TrajectoryOptions>();
        CLI::App *cmd = app.add_subcommand("trajectory", "densify and time a planned path for the actuators (CSV)");
        cmd->add_option("path", o->path, "path file of crplan plan --out")->required();
        cmd->add_option("--scene", o->scene, "the scene the path was planned in")->required()->check(CLI::ExistingFile);
        cmd->add_option("--interpolation", o->interpolation, "actuator (default) or bending");
        cmd->add_option("--rate", o->rate, "samples per second")->required();
        cmd->add_option("--max-actuator-speed", o->maxSpeed, "cm/s, every actuator")->required();
        CLI::Option *accel = cmd->add_option("--max-actuator-accel", o->maxAccel, "cm/s^2, every actuator");
        cmd->add_option("-o,--out", o->output, "trajectory CSV")->required();
        cmd->callback([o, accel] { run(*o, accel->count() > 0); });
    }
} // namespace crplan::cli
