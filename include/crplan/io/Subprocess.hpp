#pragma once
// Running helper programs (ompl_benchmark_statistics, the Slurm commands) without a shell; the tests
// run the `crplan` executable through it too.
#include <string>
#include <utility>
#include <vector>

namespace crplan::io
{
    /// The program's full path when `name` is found on PATH, else empty.
    std::string findOnPath(const std::string &name);

    /// Where a program's standard streams go: stdin is read from `input`; stdout and stderr are
    /// written (created or truncated) to `output` and `error`, both to `output` when `error` is empty.
    struct ProgramFiles
    {
        std::string input{"/dev/null"};
        std::string output;
        std::string error;
    };

    /// How a program ended.
    struct ProgramExit
    {
        int error{0};         ///< errno when it could not be started or waited for, else 0
        bool signaled{false}; ///< killed by signal number `status`
        int status{0};        ///< its exit status, or the signal number when signaled

        /// The shell's convention: the exit status, 128 + signal when killed, 127 when it did not run.
        int shellStatus() const { return error != 0 ? 127 : signaled ? 128 + status : status; }
    };

    /// Runs argv (argv[0] a path) with its standard streams on `files` and waits for it.
    ProgramExit runProgram(const std::vector<std::string> &argv, const ProgramFiles &files);

    /// Runs argv (argv[0] a path) with stdin from /dev/null and stdout and stderr both into
    /// `outputPath`; returns its exit status (128 + signal when killed, 127 when it cannot start).
    int runProgram(const std::vector<std::string> &argv, const std::string &outputPath);

    /// Runs argv (argv[0] a path) with stdin from /dev/null; its exit status as above and what it
    /// wrote to stdout and stderr, read through a pipe (so its messages survive a full disk).
    std::pair<int, std::string> runProgramCapturing(const std::vector<std::string> &argv);
} // namespace crplan::io
