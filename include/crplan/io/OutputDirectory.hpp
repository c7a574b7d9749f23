#pragma once
// A folder a command writes its outputs into (--out DIR): checked at once, made only when the
// command is about to write, and removed again if the command fails before keep(), as far as the
// command made it (folders that were missing and are still empty; never anything else), also when
// a signal ends the command.
#include "crplan/io/Interruption.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace crplan::io
{
    class OutputDirectory
    {
    public:
        /// InputError naming `option` and `dir` unless `dir` is a folder or can be made as one.
        OutputDirectory(std::filesystem::path dir, std::string option);
        ~OutputDirectory();
        OutputDirectory(const OutputDirectory &) = delete;
        OutputDirectory &operator=(const OutputDirectory &) = delete;

        const std::filesystem::path &path() const { return dir_; }
        /// Makes the missing folders; InputError naming the folder if that fails.
        void create();
        /// The command succeeded: the folders stay.
        void keep();

    private:
        std::filesystem::path dir_;
        std::string option_;
        std::vector<std::filesystem::path> made_; ///< innermost last
        std::vector<std::unique_ptr<CleanupOnSignal>> cleanup_; ///< removes them on a signal while empty
    };

    /// Makes the folder `dir` (given as `option`) for jobs that write into it later (Slurm), and
    /// keeps it; InputError naming it when it cannot be one.
    void makeOutputDirectory(const std::filesystem::path &dir, const std::string &option);
} // namespace crplan::io
