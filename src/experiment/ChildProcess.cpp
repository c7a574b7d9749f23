#include "crplan/experiment/detail/ChildProcess.hpp"

#include "crplan/io/Interruption.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace crplan
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        /// How often the parent looks at the child's time and memory.
        constexpr int watchPeriodMs = 20;

        /// A pipe's two ends, closed when it goes.
        class Pipe
        {
        public:
            Pipe()
            {
                if (::pipe2(fds_, O_CLOEXEC) != 0)
                    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
            }
            ~Pipe()
            {
                closeRead();
                closeWrite();
            }
            Pipe(const Pipe &) = delete;
            Pipe &operator=(const Pipe &) = delete;
            int read() const { return fds_[0]; }
            int write() const { return fds_[1]; }
            void closeRead() { closeEnd(0); }
            void closeWrite() { closeEnd(1); }

        private:
            void closeEnd(int end)
            {
                if (fds_[end] >= 0)
                    ::close(fds_[end]);
                fds_[end] = -1;
            }
            int fds_[2]{-1, -1};
        };

        /// Resident memory of process `pid` in MB (0 when it cannot be read).
        double residentMB(pid_t pid)
        {
            std::ifstream statm("/proc/" + std::to_string(pid) + "/statm");
            long size = 0, resident = 0;
            statm >> size >> resident;
            return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
        }

        [[noreturn]] void runChild(const std::function<std::string()> &work, Pipe &pipe)
        {
            ::prctl(PR_SET_PDEATHSIG, SIGKILL);
            pipe.closeRead();
            int status = 0;
            try
            {
                const std::string result = work();
                for (std::size_t written = 0; written < result.size();)
                {
                    const ssize_t n = ::write(pipe.write(), result.data() + written, result.size() - written);
                    if (n < 0 && errno != EINTR)
                        _exit(4);
                    written += n > 0 ? std::size_t(n) : 0;
                }
            }
            catch (const std::exception &e)
            {
                std::cerr << "crplan: the run failed: " << e.what() << std::endl;
                status = 3;
            }
            catch (...)
            {
                status = 3;
            }
            // _exit: the parent's atexit handlers, static destructors and stdio buffers are not ours.
            std::cerr.flush();
            _exit(status);
        }

        bool isInterruption(int signal) { return signal == SIGINT || signal == SIGTERM || signal == SIGHUP; }

        /// Reads what is available; false at end of file.
        bool readSome(int fd, std::string &into)
        {
            char buffer[65536];
            const ssize_t n = ::read(fd, buffer, sizeof buffer);
            if (n > 0)
                into.append(buffer, std::size_t(n));
            return n > 0 || (n < 0 && errno == EINTR);
        }
    } // namespace

    detail::ChildOutcome detail::runInChild(const std::function<std::string()> &work, const detail::ChildLimits &limits)
    {
        Pipe pipe;
        const double baselineMB = residentMB(::getpid());
        std::fflush(nullptr); // or the child would write the parent's buffered output once more
        const Clock::time_point start = Clock::now();
        pid_t pid = -1;
        {
            // The child must never run the parent's signal cleanup (it would remove the parent's
            // files): signals wait until it has the default handling back.
            const io::HeldInterruptions held;
            pid = ::fork();
            if (pid == 0)
                io::resetInterruptionHandling();
        }
        if (pid < 0)
            throw std::runtime_error(std::string("cannot fork a child process: ") + std::strerror(errno));
        if (pid == 0)
            runChild(work, pipe);
        pipe.closeWrite();

        detail::ChildOutcome outcome;
        std::string output;
        const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
        for (bool open = true; open;)
        {
            pollfd watched{pipe.read(), POLLIN, 0};
            if (::poll(&watched, 1, watchPeriodMs) > 0)
                open = readSome(pipe.read(), output);
            outcome.peakMemoryMB = std::max(outcome.peakMemoryMB, residentMB(pid));
            const bool overTime = elapsed() > limits.seconds;
            const bool overMemory = outcome.peakMemoryMB - baselineMB > limits.memoryMB;
            if (open && (overTime || overMemory))
            {
                ::kill(pid, SIGKILL);
                outcome.ending = overTime ? detail::ChildOutcome::Ending::OverTime : detail::ChildOutcome::Ending::OverMemory;
                break;
            }
        }
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
        {
        }
        outcome.wallTime = elapsed();
        if (outcome.ending == detail::ChildOutcome::Ending::OverTime || outcome.ending == detail::ChildOutcome::Ending::OverMemory)
            return outcome;
        if (WIFSIGNALED(status))
        {
            outcome.signal = WTERMSIG(status);
            outcome.ending = isInterruption(outcome.signal) ? detail::ChildOutcome::Ending::Interrupted
                                                            : detail::ChildOutcome::Ending::Crashed;
            return outcome;
        }
        outcome.exitStatus = WEXITSTATUS(status);
        if (outcome.exitStatus == 0 && !output.empty())
        {
            outcome.ending = detail::ChildOutcome::Ending::Finished;
            outcome.result = std::move(output);
        }
        return outcome;
    }
} // namespace crplan
