#pragma once
// The ranges of the command line's numeric options, checked by CLI11 before a command runs, with
// messages in words: "--merge: must be at least 1", not CLI11's "Value 0 not in range 0.000000 to
// 1797…" (309 digits).
#include <CLI/CLI.hpp>

namespace crplan::cli
{
    /// A number >= lowest (e.g. a count: atLeast(1)).
    CLI::Validator atLeast(double lowest);
    /// A number in [lowest, highest].
    CLI::Validator between(double lowest, double highest);
    /// A finite number > 0 (a length, a speed).
    CLI::Validator positive();
} // namespace crplan::cli
