#include "OptionRanges.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace crplan::cli
{
    namespace
    {
        /// "1", "0.001", "4294967295", "1e+06" as the user would write them.
        std::string text(double value)
        {
            char out[32];
            std::snprintf(out, sizeof out, "%.15g", value);
            return out;
        }

        /// A validator that reads the value as a number and asks `within` of it; `range` says what
        /// was asked, for the message and for --help.
        CLI::Validator numberWhere(const std::function<bool(double)> &within, const std::string &range)
        {
            return CLI::Validator(
                [within, range](std::string &input) -> std::string
                {
                    double value = 0.0;
                    if (!CLI::detail::lexical_cast(input, value))
                        return "'" + input + "' is not a number";
                    // NaN fails every comparison, so `within` refuses it too.
                    return within(value) ? std::string() : "must be " + range + " (got " + input + ")";
                },
                range);
        }
    } // namespace

    CLI::Validator atLeast(double lowest)
    {
        return numberWhere([lowest](double value) { return value >= lowest; }, "at least " + text(lowest));
    }

    CLI::Validator between(double lowest, double highest)
    {
        return numberWhere([lowest, highest](double value) { return value >= lowest && value <= highest; },
                           "between " + text(lowest) + " and " + text(highest));
    }

    CLI::Validator positive()
    {
        return numberWhere([](double value) { return value > 0.0 && std::isfinite(value); },
                           "a positive finite number");
    }
} // namespace crplan::cli
