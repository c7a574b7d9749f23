#pragma once
// The one way crplan sets a planner's parameters by name (`crplan plan --set`, benchmark configs, the
// thesis sweep, Python): each value is read strictly as its parameter's type and checked against
// the values the parameter allows before the planner sees it (docs/planners.md §9).
#include <ompl/base/Planner.h>

#include <map>
#include <string>
#include <vector>

namespace crplan
{
    /// The values one parameter of one planner accepts: the type the planner declared it with and
    /// the range of OMPL's range suggestion, or crplan's own range where OMPL asserts, throws or
    /// overruns its time limit inside that suggestion.
    struct ParameterDomain
    {
        enum class Kind
        {
            Boolean, ///< 0, 1, true or false
            Integer, ///< whole numbers from `lower` to `upper`
            Real,    ///< numbers from `lower` (excluded if `lowerExcluded`) to `upper`
            Choice,  ///< one of `choices`
            Text     ///< any text (the planner's own setter checks it)
        };
        Kind kind{Kind::Text};
        double lower{0.0};
        double upper{0.0};
        bool lowerExcluded{false};
        std::vector<std::string> choices;
        std::string reason; ///< why crplan's range is not OMPL's; empty where it is

        /// In words: "0, 1, true or false", "an integer from 10 to 10000", "a number in (0, 1]", …
        std::string describe() const;
    };

    /// The domain of the parameter `key` of `planner`; throws InputError naming the planner's
    /// parameters if it has none called `key`.
    ParameterDomain parameterDomain(const ompl::base::Planner &planner, const std::string &key);

    /// Checks every value against its parameter's domain, sets them, then checks the combination
    /// (parameters that need others, docs/planners.md §9); throws InputError naming the planner, the
    /// parameter, the value and what it accepts. Booleans are set as OMPL reads them (0 or 1).
    void setPlannerParameters(ompl::base::Planner &planner, const std::map<std::string, std::string> &values);

    /// Parameter name → current value (the defaults on a fresh planner).
    std::map<std::string, std::string> plannerParameters(const ompl::base::Planner &planner);
} // namespace crplan
