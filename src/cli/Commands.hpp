#pragma once
// Each subcommand registers itself on the top-level app; their callbacks throw on bad input and
// main() turns that into a message on stderr and a non-zero exit.
#include <CLI/CLI.hpp>

namespace crplan::cli
{
    void addKinematicsCommands(CLI::App &app);  // fk, ik
    void addBenchCommand(CLI::App &app);        // bench
    void addCheckCommand(CLI::App &app);        // check
}  // namespace crplan::cli
