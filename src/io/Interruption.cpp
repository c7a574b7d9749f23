#include "crplan/io/Interruption.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>

namespace crplan::io
{
    struct CleanupOnSignal::Entry
    {
        Kind kind;
        std::string path; ///< absolute; never changed while registered
        pid_t pid{0};
        std::size_t slot{0};
    };

    namespace
    {
        using Entry = CleanupOnSignal::Entry;
        using Kind = CleanupOnSignal::Kind;

        /// What the handlers see: the registered entries and whether to defer. A signal handler can
        /// only reach process-wide state; every member is a lock-free atomic.
        struct Registry
        {
            static constexpr std::size_t kSlots = 1024;
            std::array<std::atomic<Entry *>, kSlots> slots{};
            std::atomic<int> handlersRunning{0};
            std::atomic<int> deferrals{0};
            std::atomic<int> pending{0};
            std::atomic<int> steps{0};   ///< UninterruptedSteps in progress
            std::atomic<int> delayed{0}; ///< the signal that waits for them
        };
        Registry registry;

        constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

        sigset_t interruptionSet()
        {
            sigset_t set;
            sigemptyset(&set);
            for (const int s : kSignals)
                sigaddset(&set, s);
            return set;
        }

        bool isDotOrDotDot(const char *name)
        {
            return name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'));
        }

        /// Removes `name` in the folder `parent` with everything in it, using only system calls
        /// (async-signal-safe); folders deeper than a few levels are left.
        void removeTree(int parent, const char *name, int depth)
        {
            const int fd = ::openat(parent, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
            if (fd >= 0)
            {
                alignas(dirent64) char buffer[4096];
                for (ssize_t n; (n = ::getdents64(fd, buffer, sizeof buffer)) > 0;)
                    for (ssize_t at = 0; at < n;)
                    {
                        const auto *entry = reinterpret_cast<const dirent64 *>(buffer + at);
                        at += entry->d_reclen;
                        if (isDotOrDotDot(entry->d_name))
                            continue;
                        if (entry->d_type == DT_DIR && depth < 8)
                            removeTree(fd, entry->d_name, depth + 1);
                        else
                            ::unlinkat(fd, entry->d_name, 0);
                    }
                ::close(fd);
            }
            ::unlinkat(parent, name, AT_REMOVEDIR);
        }

        /// Kills the helper programs; when `reap`, waits for them (they may be writing into a folder
        /// about to be removed).
        void endChildren(bool reap)
        {
            for (auto &slot : registry.slots)
                if (const Entry *e = slot.load(); e && e->kind == Kind::Child && e->pid > 0)
                {
                    ::kill(e->pid, SIGKILL);
                    if (reap)
                        while (::waitpid(e->pid, nullptr, 0) < 0 && errno == EINTR)
                        {
                        }
                }
        }

        void removeEntries()
        {
            for (auto &slot : registry.slots)
                if (const Entry *e = slot.load())
                {
                    if (e->kind == Kind::File)
                        ::unlink(e->path.c_str());
                    else if (e->kind == Kind::Folder)
                        removeTree(AT_FDCWD, e->path.c_str(), 0);
                }
            // Folders made one inside another: repeat until none goes (innermost first, any order).
            for (bool removed = true; removed;)
            {
                removed = false;
                for (auto &slot : registry.slots)
                    if (const Entry *e = slot.load(); e && e->kind == Kind::EmptyFolder)
                        removed |= ::rmdir(e->path.c_str()) == 0;
            }
        }

        void onSignal(int signal)
        {
            const int savedErrno = errno;
            registry.handlersRunning.fetch_add(1);
            int expected = 0;
            const bool defer = registry.deferrals.load() > 0 && registry.pending.compare_exchange_strong(expected, signal);
            if (!defer && registry.steps.load() > 0)
            {
                registry.delayed.store(signal); // the last step to end raises it again
                registry.handlersRunning.fetch_sub(1);
                errno = savedErrno;
                return;
            }
            endChildren(!defer);
            if (!defer)
                removeEntries();
            registry.handlersRunning.fetch_sub(1);
            if (!defer)
            {
                // Die by the signal, as without a handler: it is blocked here and arrives on return.
                struct sigaction fallback{};
                fallback.sa_handler = SIG_DFL;
                ::sigaction(signal, &fallback, nullptr);
                ::raise(signal);
            }
            errno = savedErrno;
        }
    } // namespace

    void handleInterruptions()
    {
        struct sigaction action{};
        action.sa_handler = onSignal;
        action.sa_mask = interruptionSet(); // one handler at a time
        action.sa_flags = SA_RESTART;
        for (const int s : kSignals)
        {
            // One ignored from the start (nohup, a shell's background job) stays ignored.
            struct sigaction current{};
            if (::sigaction(s, nullptr, &current) == 0 && current.sa_handler != SIG_IGN)
                ::sigaction(s, &action, nullptr);
        }
    }

    void resetInterruptionHandling()
    {
        struct sigaction fallback{};
        fallback.sa_handler = SIG_DFL;
        for (const int s : kSignals)
            ::sigaction(s, &fallback, nullptr);
    }

    Interrupted::Interrupted(const std::string &message, int signal)
        : std::runtime_error(message)
        , signal_(signal)
    {
    }

    int pendingInterruption() { return registry.pending.load(); }

    void stopIfInterrupted(const std::string &what)
    {
        if (const int signal = pendingInterruption())
            throw Interrupted(std::string("interrupted by ") + ::strsignal(signal) + (what.empty() ? "" : ": " + what),
                              signal);
    }

    DeferredInterruption::DeferredInterruption() { registry.deferrals.fetch_add(1); }

    DeferredInterruption::~DeferredInterruption() { registry.deferrals.fetch_sub(1); }

    UninterruptedStep::UninterruptedStep() { registry.steps.fetch_add(1); }

    UninterruptedStep::~UninterruptedStep()
    {
        if (registry.steps.fetch_sub(1) == 1)
            if (const int signal = registry.delayed.exchange(0))
                ::raise(signal);
    }

    HeldInterruptions::HeldInterruptions()
    {
        const sigset_t set = interruptionSet();
        ::pthread_sigmask(SIG_BLOCK, &set, &saved_);
    }

    HeldInterruptions::~HeldInterruptions() { ::pthread_sigmask(SIG_SETMASK, &saved_, nullptr); }

    namespace
    {
        /// Makes the complete entry visible to the handlers; the slot it took, or kSlots when all
        /// are taken (then it is not cleaned up on a signal).
        std::size_t enroll(Entry *entry)
        {
            for (std::size_t i = 0; i < Registry::kSlots; ++i)
            {
                Entry *none = nullptr;
                if (registry.slots[i].compare_exchange_strong(none, entry))
                    return i;
            }
            return Registry::kSlots;
        }
    } // namespace

    CleanupOnSignal::CleanupOnSignal(Kind kind, const std::filesystem::path &path)
        : entry_(new Entry{kind, std::filesystem::absolute(path).string()})
    {
        entry_->slot = enroll(entry_);
    }

    CleanupOnSignal::CleanupOnSignal(pid_t child)
        : entry_(new Entry{Kind::Child, {}, child})
    {
        entry_->slot = enroll(entry_);
    }

    CleanupOnSignal::~CleanupOnSignal()
    {
        if (entry_->slot < Registry::kSlots)
            registry.slots[entry_->slot].store(nullptr);
        // A handler on another thread may still be reading the entry.
        while (registry.handlersRunning.load() != 0)
            ::sched_yield();
        delete entry_;
    }
} // namespace crplan::io
