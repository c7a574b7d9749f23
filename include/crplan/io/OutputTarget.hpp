#pragma once
// Where an output may go. A command checks each of its outputs with this before any long work, so
// that a wrong name costs nothing; OutputFile checks again when it writes.
#include <filesystem>
#include <string>

namespace crplan::io
{
    /// The file that writing `path` replaces: `path` itself, or when it is a symbolic link (a chain
    /// of them) to a regular file or to nothing yet, the file the link names, so that the link
    /// stays a link. Its folder must be a folder (missing folders are allowed when `missingFolders`,
    /// for outputs in a directory the command will make: then the nearest existing one must be a
    /// writable folder). InputError naming `option` (if not empty) and `path` when it is, or links
    /// to, a directory, a device, a FIFO or a socket, or when its folder is not a writable folder.
    std::filesystem::path checkOutputTarget(const std::filesystem::path &path, const std::string &option = "",
                                            bool missingFolders = false);

    /// InputError naming `name` unless `folder` is a writable folder, or, when `mayBeMissing`, its
    /// nearest existing ancestor is one.
    void checkOutputFolder(const std::filesystem::path &folder, const std::string &name, bool mayBeMissing);

    /// "option path" or "path": how messages name an output.
    std::string describeOutput(const std::filesystem::path &path, const std::string &option);
} // namespace crplan::io
