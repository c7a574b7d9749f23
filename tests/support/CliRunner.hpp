#pragma once
// Runs a program as a subprocess and captures its exit code, stdout and stderr separately, for
// tests of the `crplan` command line. No shell is involved: arguments reach the program verbatim.
// The spawning is the CLI's own (src/cli/Subprocess.hpp, in crplan_cli_commands).
//
//     const auto r = crplan::test::runCrplan({"fk", "--robot", robot, "--skp", "30 0 0", "--json"});
//     EXPECT_EQ(r.exitCode, 0) << r.describe();
#include "Files.hpp"

#include "crplan/io/Subprocess.hpp"

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace crplan::test
{
    struct CliResult
    {
        int exitCode{-1}; ///< the program's exit status, or 128 + signal number if it was killed
        bool signaled{false};
        std::string out; ///< everything written to stdout
        std::string err; ///< everything written to stderr

        /// For assertion messages: the exit code and both streams.
        std::string describe() const
        {
            return "exit code " + std::to_string(exitCode) + (signaled ? " (killed by a signal)" : "") +
                   "\n--- stdout ---\n" + out + "\n--- stderr ---\n" + err;
        }
    };

    /// Runs argv[0] (looked up on PATH if it has no '/') with the given arguments, feeding it
    /// `input` on stdin, and waits for it. Throws std::runtime_error if it cannot be started.
    inline CliResult runCommand(const std::vector<std::string> &argv, const std::string &input = "")
    {
        if (argv.empty())
            throw std::invalid_argument("runCommand: empty command line");
        std::vector<std::string> resolved = argv;
        if (argv[0].find('/') == std::string::npos && (resolved[0] = io::findOnPath(argv[0])).empty())
            throw std::runtime_error("cannot start " + argv[0] + ": not found on PATH");
        const TempDir scratch;
        const io::ProgramFiles files{scratch.write("stdin", input), scratch.file("stdout"), scratch.file("stderr")};
        const io::ProgramExit exit = io::runProgram(resolved, files);
        if (exit.error != 0)
            throw std::runtime_error("cannot run " + argv[0] + ": " + std::strerror(exit.error));

        CliResult result;
        result.signaled = exit.signaled;
        result.exitCode = exit.shellStatus();
        result.out = readFile(files.output);
        result.err = readFile(files.error);
        return result;
    }

#ifdef CRPLAN_CLI
    /// Runs the built `crplan` command with `arguments`.
    inline CliResult runCrplan(const std::vector<std::string> &arguments, const std::string &input = "")
    {
        std::vector<std::string> argv{CRPLAN_CLI};
        argv.insert(argv.end(), arguments.begin(), arguments.end());
        return runCommand(argv, input);
    }

    /// `crplan arguments…` run by bash after `setup` (e.g. "ulimit -f 4"), with stdout sent to
    /// `stdoutFile` when given.
    inline CliResult runInShell(const std::string &setup, const std::vector<std::string> &arguments,
                                const std::string &stdoutFile = "")
    {
        std::vector<std::string> argv{"bash", "-c",
                                      setup + "; exec \"$0\" \"$@\"" + (stdoutFile.empty() ? "" : " > " + stdoutFile),
                                      CRPLAN_CLI};
        argv.insert(argv.end(), arguments.begin(), arguments.end());
        return runCommand(argv);
    }
#endif
} // namespace crplan::test
