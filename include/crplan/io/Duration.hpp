#pragma once
// How progress lines write a time span (the benchmark's and Slurm's ETAs).
#include <string>

namespace crplan::io
{
    /// Whole seconds, compact: "42s", "3m07s", "2h05m" (minutes dropped from hours on).
    std::string compactDuration(double seconds);
} // namespace crplan::io
