#pragma once
// How the CLI's progress lines write a time span (benchmark and Slurm ETAs).
#include <string>

namespace crplan::cli
{
    /// Whole seconds, compact: "42s", "3m07s", "2h05m" (minutes dropped from hours on).
    std::string compactDuration(double seconds);
} // namespace crplan::cli
