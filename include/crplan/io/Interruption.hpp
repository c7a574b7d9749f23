#pragma once
// What SIGINT, SIGTERM and SIGHUP do to a command (docs/architecture.md "Outputs"): by default the
// command ends at once, by the signal, after its handler has removed every temporary, staging folder
// and lock it had made and killed every helper program it had started (each registered as a
// CleanupOnSignal for as long as it exists); while a DeferredInterruption exists the signal is only
// noted, and the command stops at its next safe point (a benchmark after the run in flight) by
// throwing Interrupted, which unwinds through the same objects' destructors.
//
// The handlers are process-wide by nature; all their state is in this module and touched only with
// async-signal-safe operations (atomics, unlink, rmdir, kill, waitpid).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <signal.h>
#include <sys/types.h>

namespace crplan::io
{
    /// Installs the handlers (main() does, once). Without them the signals keep their default
    /// action; one that is ignored already (nohup, a shell's background job) stays ignored.
    void handleInterruptions();

    /// Restores the default action of the three signals: a forked child that must not run its
    /// parent's cleanup (it would remove the parent's files).
    void resetInterruptionHandling();

    /// Thrown at a safe point after a deferred signal.
    class Interrupted : public std::runtime_error
    {
    public:
        Interrupted(const std::string &message, int signal);
        int signal() const { return signal_; }

    private:
        int signal_;
    };

    /// The signal noted while a DeferredInterruption existed, or 0.
    int pendingInterruption();

    /// A safe point: throws Interrupted ("interrupted by <signal>" and `what`) when a signal is pending.
    void stopIfInterrupted(const std::string &what = "");

    /// While one exists, the signals are noted instead of ending the command (a second one ends it
    /// at once); helper programs are killed either way.
    class DeferredInterruption
    {
    public:
        DeferredInterruption();
        ~DeferredInterruption();
        DeferredInterruption(const DeferredInterruption &) = delete;
        DeferredInterruption &operator=(const DeferredInterruption &) = delete;
    };

    /// While one exists (on any thread), a signal that would end the command waits until it is gone,
    /// then ends it: a short step that must be whole, such as an OutputSet's renames.
    class UninterruptedStep
    {
    public:
        UninterruptedStep();
        ~UninterruptedStep();
        UninterruptedStep(const UninterruptedStep &) = delete;
        UninterruptedStep &operator=(const UninterruptedStep &) = delete;
    };

    /// Holds the three signals back in this thread while it exists, so that making a file (or
    /// starting a program) and registering its CleanupOnSignal happen as one step.
    class HeldInterruptions
    {
    public:
        HeldInterruptions();
        ~HeldInterruptions();
        HeldInterruptions(const HeldInterruptions &) = delete;
        HeldInterruptions &operator=(const HeldInterruptions &) = delete;

    private:
        sigset_t saved_; ///< the thread's signal mask before
    };

    /// One thing a signal that ends the command must undo, for as long as this object exists.
    class CleanupOnSignal
    {
    public:
        enum class Kind
        {
            File,        ///< unlinked
            Folder,      ///< removed with everything in it
            EmptyFolder, ///< removed if empty
            Child        ///< killed (SIGKILL) and reaped before any file is removed
        };
        CleanupOnSignal(Kind kind, const std::filesystem::path &path);
        /// A helper program, Kind::Child.
        explicit CleanupOnSignal(pid_t child);
        ~CleanupOnSignal();
        CleanupOnSignal(const CleanupOnSignal &) = delete;
        CleanupOnSignal &operator=(const CleanupOnSignal &) = delete;

        struct Entry;

    private:
        Entry *entry_;
    };
} // namespace crplan::io
