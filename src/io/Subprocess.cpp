#include "crplan/io/Subprocess.hpp"

#include "crplan/io/Interruption.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <functional>
#include <cstdlib>
#include <fcntl.h>
#include <memory>
#include <sstream>

extern char **environ;

namespace crplan::io
{
    namespace
    {
        class FileActions
        {
        public:
            FileActions() { posix_spawn_file_actions_init(&actions_); }
            ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
            FileActions(const FileActions &) = delete;
            FileActions &operator=(const FileActions &) = delete;
            posix_spawn_file_actions_t *get() { return &actions_; }

        private:
            posix_spawn_file_actions_t actions_;
        };

        /// The program starts with no signal blocked (the caller holds SIGINT etc. back while it
        /// starts it, and a blocked mask would be inherited).
        class SpawnAttributes
        {
        public:
            SpawnAttributes()
            {
                posix_spawnattr_init(&attributes_);
                sigset_t none;
                sigemptyset(&none);
                posix_spawnattr_setsigmask(&attributes_, &none);
                posix_spawnattr_setflags(&attributes_, POSIX_SPAWN_SETSIGMASK);
            }
            ~SpawnAttributes() { posix_spawnattr_destroy(&attributes_); }
            SpawnAttributes(const SpawnAttributes &) = delete;
            SpawnAttributes &operator=(const SpawnAttributes &) = delete;
            const posix_spawnattr_t *get() const { return &attributes_; }

        private:
            posix_spawnattr_t attributes_;
        };
    } // namespace

    std::string findOnPath(const std::string &name)
    {
        const char *path = std::getenv("PATH");
        std::istringstream dirs(path != nullptr ? path : "");
        for (std::string dir; std::getline(dirs, dir, ':');)
        {
            const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
            if (access(candidate.c_str(), X_OK) == 0)
                return candidate;
        }
        return {};
    }

    namespace
    {
        /// Starts argv with `actions` on its streams, calls `whileRunning` (e.g. to read its output)
        /// and waits for it.
        ProgramExit spawnAndWait(const std::vector<std::string> &argv, FileActions &actions,
                                 const std::function<void()> &whileRunning)
        {
            std::vector<char *> args;
            for (const std::string &a : argv)
                args.push_back(const_cast<char *>(a.c_str()));
            args.push_back(nullptr);
            const SpawnAttributes attributes;
            pid_t pid = 0;
            std::unique_ptr<io::CleanupOnSignal> child; // a signal that ends crplan ends the program first
            {
                const io::HeldInterruptions held;
                if (const int failed = posix_spawn(&pid, args[0], actions.get(), attributes.get(), args.data(), environ))
                    return {failed};
                child = std::make_unique<io::CleanupOnSignal>(pid);
            }
            if (whileRunning)
                whileRunning();
            int status = 0;
            while (waitpid(pid, &status, 0) < 0)
                if (errno != EINTR)
                    return {errno};
            if (WIFSIGNALED(status))
                return {0, true, WTERMSIG(status)};
            return {0, false, WEXITSTATUS(status)};
        }
    } // namespace

    ProgramExit runProgram(const std::vector<std::string> &argv, const ProgramFiles &files)
    {
        if (argv.empty())
            return {EINVAL};
        FileActions actions;
        const int created = O_WRONLY | O_CREAT | O_TRUNC;
        posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, files.input.c_str(), O_RDONLY, 0);
        posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, files.output.c_str(), created, 0644);
        if (files.error.empty())
            posix_spawn_file_actions_adddup2(actions.get(), STDOUT_FILENO, STDERR_FILENO);
        else
            posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO, files.error.c_str(), created, 0644);
        return spawnAndWait(argv, actions, {});
    }

    std::pair<int, std::string> runProgramCapturing(const std::vector<std::string> &argv)
    {
        if (argv.empty())
            return {127, {}};
        int ends[2];
        if (pipe2(ends, O_CLOEXEC) != 0)
            return {127, std::string("cannot create a pipe: ") + std::strerror(errno)};
        FileActions actions;
        posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_adddup2(actions.get(), ends[1], STDOUT_FILENO);
        posix_spawn_file_actions_adddup2(actions.get(), ends[1], STDERR_FILENO);
        std::string output;
        const ProgramExit exit = spawnAndWait(argv, actions,
                                              [&]
                                              {
                                                  close(ends[1]);
                                                  ends[1] = -1;
                                                  char buffer[4096];
                                                  for (ssize_t n; (n = read(ends[0], buffer, sizeof buffer)) != 0;)
                                                      if (n > 0)
                                                          output.append(buffer, std::size_t(n));
                                                      else if (errno != EINTR)
                                                          break;
                                              });
        close(ends[0]);
        if (ends[1] >= 0)
            close(ends[1]);
        return {exit.shellStatus(), std::move(output)};
    }

    int runProgram(const std::vector<std::string> &argv, const std::string &outputPath)
    {
        return runProgram(argv, ProgramFiles{"/dev/null", outputPath, ""}).shellStatus();
    }
} // namespace crplan::io
