#include "crplan/base/TimeLimit.hpp"

#include "crplan/core/Error.hpp"

#include <sstream>

namespace crplan
{
    void checkTimeLimit(double seconds, const std::string &what)
    {
        if (seconds > 0.0 && seconds <= maxTimeLimit) // false for NaN
            return;
        std::ostringstream message;
        message << what << " = " << seconds << " s: expected a time limit in (0, " << maxTimeLimit
                << "] s (a year at most)";
        throw InputError(message.str());
    }
} // namespace crplan
