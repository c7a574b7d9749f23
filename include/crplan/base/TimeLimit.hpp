#pragma once
// The longest time limit crplan gives a planner, and the check every time limit passes before it
// becomes a deadline (`crplan plan --time`, a benchmark's time_limit, planScene's time per leg).
#include <string>

namespace crplan
{
    /// A year, in seconds: longer than any run, and far below where OMPL's deadline breaks. OMPL adds
    /// a time limit to the clock's 64-bit count of nanoseconds since 1970, which overflows for limits
    /// from about 7e9 s; the deadline then lies in the past and planners stop at once (docs/planners.md §9).
    constexpr double maxTimeLimit = 365.0 * 24.0 * 3600.0;

    /// Throws InputError naming `what` unless `seconds` is a number in (0, maxTimeLimit].
    void checkTimeLimit(double seconds, const std::string &what);
} // namespace crplan
