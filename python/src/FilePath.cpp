#include "FilePath.hpp"

#include "crplan/core/Error.hpp"

namespace crplan::python
{
    FilePath checkedFilePath(std::string path)
    {
        if (path.empty())
            throw InputError("file name '': empty, expected a file");
        if (path.find('\0') != std::string::npos)
        {
            std::string shown;
            for (const char c : path)
                shown += c == '\0' ? std::string("\\x00") : std::string(1, c);
            throw InputError("file name '" + shown + "': holds a NUL character, which no file name can");
        }
        return {std::move(path)};
    }
} // namespace crplan::python
