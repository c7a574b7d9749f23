#pragma once
// Each subcommand registers itself on the top-level app; their callbacks throw on bad input and
// main() turns that into a message on stderr and a non-zero exit.
#include <CLI/CLI.hpp>

namespace crplan::cli
{
    void addKinematicsCommands(CLI::App &app);  // fk, ik
    void addPerfCommand(CLI::App &app);         // perf
    void addVoxelizeCommand(CLI::App &app);     // voxelize
    void addDistanceFieldCommand(CLI::App &app); // distance-field
    void addPlanCommands(CLI::App &app);        // plan, planners
    void addCheckCommand(CLI::App &app);        // check
    void addBenchmarkCommand(CLI::App &app);    // benchmark
    void addRenderCommand(CLI::App &app);       // render
    void addThesisSweepCommand(CLI::App &app);  // thesis-sweep
    void addViewCommand(CLI::App &app);         // view
    void addTrajectoryCommand(CLI::App &app);   // trajectory
    void addTeleopCommand(CLI::App &app);       // teleop
    void addProblemsCommand(CLI::App &app);     // problems generate, problems list

    /// Thrown after a command has written its output, to end with a status other than 0 (e.g. a
    /// plan that did not reach its goal).
    struct ExitCode
    {
        int code;
    };
}  // namespace crplan::cli
