#pragma once
// Reading an input file whole (scenes, robots, maps, path files, benchmark configs), so that a
// directory, a missing file or a failed read is an InputError naming the file, never a stream error.
#include <string>

namespace crplan::io
{
    /// The bytes of the regular file `path`; throws InputError starting with `name` (e.g. "--path p.json")
    /// when it is missing, not a regular file (a directory, a device) or cannot be read to its end, or
    /// the name is empty or holds a NUL character.
    std::string readInputFile(const std::string &path, const std::string &name);

    /// Every byte of the file at `path`; empty when it is missing or unreadable (a file another
    /// process may not have written yet: a job's output, a shard's results).
    std::string readWholeFile(const std::string &path);
}  // namespace crplan::io
