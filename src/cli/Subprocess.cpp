#include "Subprocess.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fcntl.h>
#include <sstream>

extern char **environ;

namespace crplan::cli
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
        std::vector<char *> args;
        for (const std::string &a : argv)
            args.push_back(const_cast<char *>(a.c_str()));
        args.push_back(nullptr);
        pid_t pid = 0;
        if (const int failed = posix_spawn(&pid, args[0], actions.get(), nullptr, args.data(), environ))
            return {failed};
        int status = 0;
        while (waitpid(pid, &status, 0) < 0)
            if (errno != EINTR)
                return {errno};
        if (WIFSIGNALED(status))
            return {0, true, WTERMSIG(status)};
        return {0, false, WEXITSTATUS(status)};
    }

    int runProgram(const std::vector<std::string> &argv, const std::string &outputPath)
    {
        return runProgram(argv, ProgramFiles{"/dev/null", outputPath, ""}).shellStatus();
    }
} // namespace crplan::cli
