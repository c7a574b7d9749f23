#pragma once
// Running helper programs from the CLI (e.g. ompl_benchmark_statistics) without a shell.
#include <string>
#include <vector>

namespace crplan::cli
{
    /// The program's full path when `name` is found on PATH, else empty.
    std::string findOnPath(const std::string &name);

    /// Runs argv (argv[0] a path) with stdin from /dev/null and stdout and stderr both into
    /// `outputPath`; returns its exit status (128 + signal when killed, 127 when it cannot start).
    int runProgram(const std::vector<std::string> &argv, const std::string &outputPath);
} // namespace crplan::cli
