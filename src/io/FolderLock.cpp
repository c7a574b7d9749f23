#include "crplan/io/FolderLock.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/OutputTarget.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace crplan::io
{
    namespace
    {
        /// "pid 1234: crplan benchmark b.yaml --out d", from /proc (at most a line's start).
        std::string describeThisProcess()
        {
            std::ifstream in("/proc/self/cmdline", std::ios::binary);
            std::ostringstream bytes;
            bytes << in.rdbuf();
            std::string command = bytes.str();
            while (!command.empty() && command.back() == '\0')
                command.pop_back();
            std::replace(command.begin(), command.end(), '\0', ' ');
            std::replace(command.begin(), command.end(), '\n', ' ');
            if (command.size() > 300)
                command = command.substr(0, 300) + "…";
            return "pid " + std::to_string(::getpid()) + ": " + command;
        }

        /// What the holder wrote into the lock file (it may not have written it yet).
        std::string holderOf(int fd)
        {
            char text[512]{};
            const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
            std::string holder(text, std::size_t(std::max<ssize_t>(n, 0)));
            holder = holder.substr(0, holder.find('\n'));
            return holder.empty() ? "another crplan command" : holder;
        }

        bool sameFile(int fd, const std::filesystem::path &path)
        {
            struct stat opened{}, named{};
            return ::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &named) == 0 && opened.st_dev == named.st_dev &&
                   opened.st_ino == named.st_ino;
        }
    } // namespace

    FolderLock::FolderLock(const std::filesystem::path &folder, const std::string &name, const std::string &option)
        : path_(folder / ("." + name + ".lock"))
    {
        const std::string where = describeOutput(folder, option);
        // The holder removes the file when it is done: a file opened just before that is not the
        // lock any more, so it is opened again until the locked one is the one with the name.
        for (int attempt = 0; attempt < 100; ++attempt)
        {
            {
                const HeldInterruptions held;
                fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
                if (fd_ >= 0)
                    cleanup_ = std::make_unique<CleanupOnSignal>(CleanupOnSignal::Kind::File, path_);
            }
            if (fd_ < 0)
                throw InputError(where + ": cannot create the lock " + path_.string() + " (" + std::strerror(errno) + ")");
            if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
            {
                const int error = errno;
                const std::string holder = holderOf(fd_);
                cleanup_.reset(); // the file is the holder's
                ::close(fd_);
                fd_ = -1;
                if (error == EWOULDBLOCK)
                    throw InputError(where + ": already being written by " + holder +
                                     "; wait for it to end, or choose another " + (option.empty() ? "folder" : option));
                throw InputError(where + ": cannot lock " + path_.string() + " (" + std::strerror(error) + ")");
            }
            if (sameFile(fd_, path_))
                break;
            cleanup_.reset();
            ::close(fd_);
            fd_ = -1;
        }
        if (fd_ < 0)
            throw InputError(where + ": cannot lock " + path_.string() + " (it keeps being replaced)");
        const std::string holder = describeThisProcess() + "\n";
        if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, holder.data(), holder.size(), 0) != ssize_t(holder.size()))
        {
            const int error = errno;
            ::unlink(path_.c_str());
            ::close(fd_);
            throw InputError(where + ": cannot write the lock " + path_.string() + " (" +
                             std::strerror(error != 0 ? error : ENOSPC) + ")");
        }
    }

    FolderLock::~FolderLock()
    {
        // Removed while still held, so that no one takes a lock on a file about to go.
        ::unlink(path_.c_str());
        ::close(fd_);
    }
} // namespace crplan::io
