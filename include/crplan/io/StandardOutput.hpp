#pragma once
// Standard output as an output like any other: a write that fails (a full disk, a closed pipe
// reader, /dev/full) is an error, not a silent loss.
#include <string_view>

namespace crplan::io
{
    /// Writes `text` to stdout and flushes it; InputError "cannot write standard output: <reason>",
    /// also when anything written to stdout or std::cout before was lost.
    void writeStandardOutput(std::string_view text);

    /// Flushes std::cout and stdout and closes stdout, at the end of a program; the same InputError
    /// if anything written to either was lost.
    void closeStandardOutput();
} // namespace crplan::io
