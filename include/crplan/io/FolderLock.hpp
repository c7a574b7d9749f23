#pragma once
// One writer per set of outputs: a command that writes a folder (`benchmark --out`, `--resume`,
// `--merge`, `thesis-sweep --out`) holds this lock for as long as it may write there, so that a
// second command for the same outputs is refused instead of mixing its runs or files with the first's.
#include "crplan/io/Interruption.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace crplan::io
{
    class FolderLock
    {
    public:
        /// Locks (flock) the hidden file `folder`/.`name`.lock, which `folder` must hold or be able
        /// to, and writes the holder's pid and command line into it. InputError naming `option`,
        /// `folder` and the holder when another process holds it. A file left by a killed holder
        /// is taken over; the file goes with the lock, on a signal too.
        FolderLock(const std::filesystem::path &folder, const std::string &name, const std::string &option);
        ~FolderLock();
        FolderLock(const FolderLock &) = delete;
        FolderLock &operator=(const FolderLock &) = delete;

    private:
        std::filesystem::path path_;
        int fd_{-1};
        std::unique_ptr<CleanupOnSignal> cleanup_;
    };
} // namespace crplan::io
