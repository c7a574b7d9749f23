#include "crplan/io/ScratchDirectory.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/io/Interruption.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace crplan::io
{
    ScratchDirectory::ScratchDirectory(const std::filesystem::path &folder)
    {
        std::string pattern = (folder / ".crplan-XXXXXX").string();
        const HeldInterruptions held;
        if (!::mkdtemp(pattern.data()))
            throw InputError(folder.string() + ": cannot create a scratch folder (" + std::strerror(errno) + ")");
        path_ = pattern;
        cleanup_ = std::make_unique<CleanupOnSignal>(CleanupOnSignal::Kind::Folder, path_);
    }

    ScratchDirectory::~ScratchDirectory()
    {
        std::error_code ignored; // only this object's own folder, made by mkdtemp
        std::filesystem::remove_all(path_, ignored);
    }
} // namespace crplan::io
