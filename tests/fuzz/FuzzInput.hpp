#pragma once
// Helpers shared by the fuzz targets: the documented rejection, the input as text, and a
// per-process scratch file for the loaders that only read from a path.
#include "crplan/core/Error.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace crplan::fuzz
{
    /// True when `parse` runs through, false when it rejects its input with an InputError (the
    /// documented rejection of bad input); anything else escapes, for libFuzzer to report.
    template <class Parse> bool accepts(const Parse &parse)
    {
        try
        {
            parse();
            return true;
        }
        catch (const InputError &)
        {
            return false;
        }
    }

    inline std::string text(const std::uint8_t *data, std::size_t size)
    {
        return std::string(reinterpret_cast<const char *>(data), size);
    }

    /// A file in the temporary directory, named per process (parallel fuzzing jobs share the
    /// directory) and removed when the fuzzer exits normally.
    class ScratchFile
    {
    public:
        explicit ScratchFile(const std::string &extension)
            : path_((std::filesystem::temp_directory_path() / ("crplan_fuzz_" + std::to_string(::getpid()) + extension))
                        .string())
        {
        }
        ScratchFile(const ScratchFile &) = delete;
        ScratchFile &operator=(const ScratchFile &) = delete;
        ~ScratchFile()
        {
            std::error_code ignored;
            std::filesystem::remove(path_, ignored);
        }

        /// Replaces the file's content with `bytes`; returns its path.
        const std::string &write(const std::uint8_t *bytes, std::size_t size) const
        {
            std::ofstream(path_, std::ios::binary | std::ios::trunc)
                .write(reinterpret_cast<const char *>(bytes), std::streamsize(size));
            return path_;
        }

    private:
        std::string path_;
    };
} // namespace crplan::fuzz
