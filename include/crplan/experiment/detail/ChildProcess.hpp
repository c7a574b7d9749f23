#pragma once
// Running one piece of work in a forked child process under a time and a memory limit, so that
// whatever it does — crash on a signal, loop forever, exhaust memory — the caller goes on
// (benchmarks/README.md, "Crashes, hangs and resuming").
#include <functional>
#include <string>

namespace crplan::detail
{
    struct ChildLimits
    {
        double seconds{1.0};  ///< wall time from the fork; the child is killed (SIGKILL) after it
        double memoryMB{0.0}; ///< growth of its resident memory over the parent's; killed beyond it
    };

    struct ChildOutcome
    {
        enum class Ending
        {
            Finished,   ///< exited with status 0 after writing its result
            Crashed,    ///< ended by a signal, or exited without a result
            OverTime,   ///< killed at the time limit
            OverMemory, ///< killed at the memory limit
            Interrupted ///< ended by SIGINT, SIGTERM or SIGHUP: the user stopped the work
        };
        Ending ending{Ending::Crashed};
        std::string result;     ///< what work() returned, when Finished
        int signal{0};          ///< the signal that ended a Crashed or Interrupted child, else 0
        int exitStatus{0};      ///< its exit status when it exited
        double wallTime{0.0};   ///< seconds from the fork to its end
        double peakMemoryMB{0}; ///< the highest resident memory seen, MB
    };

    /// Forks; the child runs work() and passes its result back through a pipe, the parent watches
    /// the limits and reaps the child. The child dies with the parent (PR_SET_PDEATHSIG). An
    /// exception escaping work() ends the child with exit status 3 (Crashed), its message on stderr.
    ChildOutcome runInChild(const std::function<std::string()> &work, const ChildLimits &limits);
} // namespace crplan::detail
