#include "crplan/io/InputFile.hpp"

#include "crplan/core/Error.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace crplan::io
{
    std::string readInputFile(const std::string &path, const std::string &name)
    {
        // The system reads a name up to its first NUL (one from Python, or a YAML "\0"), and the
        // file system library throws on an empty one.
        if (path.empty())
            throw InputError((name.empty() ? "''" : name) + ": cannot read (an empty file name)");
        if (path.find('\0') != std::string::npos)
        {
            std::string shown; // a message is a C string: it would end at the NUL
            for (const char c : name)
                shown += c == '\0' ? std::string("\\x00") : std::string(1, c);
            throw InputError(shown + ": cannot read (the file name holds a NUL character)");
        }
        std::error_code error;
        const std::filesystem::file_status status = std::filesystem::status(path, error);
        if (!std::filesystem::exists(status))
            throw InputError(name + ": cannot read (no such file)");
        // A directory opens as a stream whose first read fails deep inside the parser.
        if (std::filesystem::is_directory(status))
            throw InputError(name + ": cannot read (a directory, expected a file)");
        if (!std::filesystem::is_regular_file(status))
            throw InputError(name + ": cannot read (not a regular file)");
        std::ifstream in(path, std::ios::binary);
        std::ostringstream bytes;
        // The stream inserter swallows read errors (and fails on an empty file): the size tells.
        if (in)
            bytes << in.rdbuf();
        const std::string text = bytes.str();
        if (!in || text.size() != std::filesystem::file_size(path, error))
            throw InputError(name + ": cannot read");
        return text;
    }

    std::string readWholeFile(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }
}  // namespace crplan::io
