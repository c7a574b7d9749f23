#pragma once
// Runs a program as a subprocess and captures its exit code, stdout and stderr separately, for
// tests of the `crplan` command line. No shell is involved: arguments reach the program verbatim.
//
//     const auto r = crplan::test::runCrplan({"fk", "--robot", robot, "--skp", "30 0 0", "--json"});
//     EXPECT_EQ(r.exitCode, 0) << r.describe();
#include "TempDir.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char **environ;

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

    namespace detail
    {
        inline std::string readWhole(const std::string &path)
        {
            std::ifstream in(path, std::ios::binary);
            std::ostringstream text;
            text << in.rdbuf();
            return text.str();
        }

        /// posix_spawn's file actions, released however the spawn ends.
        class FileActions
        {
        public:
            FileActions() { posix_spawn_file_actions_init(&actions_); }
            ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
            FileActions(const FileActions &) = delete;
            FileActions &operator=(const FileActions &) = delete;

            void open(int fd, const std::string &path, int flags)
            {
                if (const int rc = posix_spawn_file_actions_addopen(&actions_, fd, path.c_str(), flags, 0600))
                    throw std::runtime_error("posix_spawn_file_actions_addopen: " + std::string(std::strerror(rc)));
            }
            const posix_spawn_file_actions_t *get() const { return &actions_; }

        private:
            posix_spawn_file_actions_t actions_;
        };
    } // namespace detail

    /// Runs argv[0] (looked up on PATH if it has no '/') with the given arguments, feeding it
    /// `input` on stdin, and waits for it. Throws std::runtime_error if it cannot be started.
    inline CliResult runCommand(const std::vector<std::string> &argv, const std::string &input = "")
    {
        if (argv.empty())
            throw std::invalid_argument("runCommand: empty command line");
        const TempDir scratch;
        const std::string inPath = scratch.write("stdin", input);
        const std::string outPath = scratch.file("stdout"), errPath = scratch.file("stderr");
        detail::FileActions actions;
        actions.open(STDIN_FILENO, inPath, O_RDONLY);
        actions.open(STDOUT_FILENO, outPath, O_WRONLY | O_CREAT | O_TRUNC);
        actions.open(STDERR_FILENO, errPath, O_WRONLY | O_CREAT | O_TRUNC);

        std::vector<char *> args;
        for (const std::string &a : argv)
            args.push_back(const_cast<char *>(a.c_str()));
        args.push_back(nullptr);

        pid_t pid = 0;
        if (const int rc = posix_spawnp(&pid, args[0], actions.get(), nullptr, args.data(), environ))
            throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
        int status = 0;
        while (waitpid(pid, &status, 0) < 0)
            if (errno != EINTR)
                throw std::runtime_error("waitpid: " + std::string(std::strerror(errno)));

        CliResult result;
        result.signaled = WIFSIGNALED(status);
        result.exitCode = result.signaled ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
        result.out = detail::readWhole(outPath);
        result.err = detail::readWhole(errPath);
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
#endif
} // namespace crplan::test
