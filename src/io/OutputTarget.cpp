#include "crplan/io/OutputTarget.hpp"

#include "crplan/core/Error.hpp"

#include <unistd.h>

namespace crplan::io
{
    namespace
    {
        namespace fs = std::filesystem;

        std::string kindOf(fs::file_type type)
        {
            switch (type)
            {
            case fs::file_type::regular:
                return "a regular file";
            case fs::file_type::directory:
                return "a directory";
            case fs::file_type::character:
                return "a character device";
            case fs::file_type::block:
                return "a block device";
            case fs::file_type::fifo:
                return "a FIFO";
            case fs::file_type::socket:
                return "a socket";
            default:
                return "not a regular file";
            }
        }

        fs::file_type typeOf(const fs::path &path, const std::string &name, bool followLinks)
        {
            std::error_code error;
            const fs::file_status status = followLinks ? fs::status(path, error) : fs::symlink_status(path, error);
            // ENOENT and ENOTDIR are "not found"; anything else (EACCES, ELOOP) is no answer at all.
            if (status.type() == fs::file_type::none)
                throw InputError(name + ": cannot inspect " + path.string() + " (" + error.message() + ")");
            return status.type();
        }

        /// The end of the chain of symbolic links starting at `path` (absolute).
        fs::path followLinks(fs::path path, const std::string &name)
        {
            for (int hop = 0; hop < 40; ++hop)
            {
                if (typeOf(path, name, false) != fs::file_type::symlink)
                    return path;
                std::error_code error;
                const fs::path link = fs::read_symlink(path, error);
                if (error)
                    throw InputError(name + ": cannot read the link " + path.string() + " (" + error.message() + ")");
                path = link.is_absolute() ? link : path.parent_path() / link;
            }
            throw InputError(name + ": too many levels of symbolic links");
        }
    } // namespace

    std::string describeOutput(const std::filesystem::path &path, const std::string &option)
    {
        return option.empty() ? path.string() : option + " " + path.string();
    }

    void checkOutputFolder(const std::filesystem::path &folder, const std::string &name, bool mayBeMissing)
    {
        for (fs::path at = fs::absolute(folder);; at = at.parent_path())
        {
            const fs::file_type type = typeOf(at, name, true);
            if (type == fs::file_type::directory)
            {
                if (::access(at.c_str(), W_OK | X_OK) != 0)
                    throw InputError(name + ": the folder " + at.string() + " is not writable");
                return;
            }
            if (type != fs::file_type::not_found)
                throw InputError(name + ": " + at.string() + " is " + kindOf(type) + ", not a folder");
            if (!mayBeMissing || at == at.parent_path())
                throw InputError(name + ": no such folder " + at.string());
        }
    }

    std::filesystem::path checkOutputTarget(const std::filesystem::path &path, const std::string &option,
                                            bool missingFolders)
    {
        const std::string name = describeOutput(path, option);
        if (path.empty() || !path.has_filename())
            throw InputError((path.empty() ? (option.empty() ? "output" : option) : name) +
                             ": expected a file name");
        const fs::path target = followLinks(fs::absolute(path), name);
        const fs::file_type type = typeOf(target, name, true);
        if (type != fs::file_type::not_found && type != fs::file_type::regular)
            throw InputError(name + (target == fs::absolute(path) ? ": is " : ": links to " + target.string() + ", which is ") +
                             kindOf(type) + ", not a regular file");
        checkOutputFolder(target.parent_path(), name, missingFolders);
        return target;
    }
} // namespace crplan::io
