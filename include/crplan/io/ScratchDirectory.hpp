#pragma once
// A private folder with a hidden, unique name beside a command's outputs, for a tool that writes
// files of its own (a database and its journal, plots): the command moves what it keeps into its
// outputs (OutputFile::adopt, same file system), and the folder goes with whatever is left in it,
// also when a signal ends the command.
#include "crplan/io/Interruption.hpp"

#include <filesystem>
#include <memory>

namespace crplan::io
{
    class ScratchDirectory
    {
    public:
        /// Made in `folder`; InputError naming the folder if it cannot be.
        explicit ScratchDirectory(const std::filesystem::path &folder);
        ~ScratchDirectory();
        ScratchDirectory(const ScratchDirectory &) = delete;
        ScratchDirectory &operator=(const ScratchDirectory &) = delete;

        const std::filesystem::path &path() const { return path_; }

    private:
        std::filesystem::path path_;
        std::unique_ptr<CleanupOnSignal> cleanup_; ///< removes it on a signal (Interruption.hpp)
    };
} // namespace crplan::io
