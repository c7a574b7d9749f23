#pragma once
// Values at and past the ends of a planner parameter's domain (crplan/planners/PlannerParameters.hpp),
// for the tests that set every parameter of every planner.
#include "crplan/planners/PlannerParameters.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace crplan::test
{
    /// Digits enough to read back the same double.
    inline std::string exactText(double value)
    {
        std::ostringstream out;
        out.precision(17);
        out << value;
        return out.str();
    }

    /// The domain's lowest allowed value: its lower end, or just inside it when it is excluded.
    inline double lowestAllowed(const ParameterDomain &d)
    {
        return d.lowerExcluded ? d.lower + 1e-6 * (d.upper - d.lower) : d.lower;
    }

    /// Each end of the domain: both booleans, every choice, a number's lowest and highest value.
    inline std::vector<std::string> domainEnds(const ParameterDomain &d)
    {
        switch (d.kind)
        {
        case ParameterDomain::Kind::Boolean:
            return {"0", "1"};
        case ParameterDomain::Kind::Integer:
        case ParameterDomain::Kind::Real:
            return {exactText(lowestAllowed(d)), exactText(d.upper)};
        case ParameterDomain::Kind::Choice:
            return d.choices;
        case ParameterDomain::Kind::Text:
            return {};
        }
        return {};
    }

    /// Values outside the domain, the first one the likeliest to have crashed a planner: a number
    /// just below its lower end (or the excluded end itself), just above its upper end, one that is not
    /// whole for integers, and malformed text; for booleans and choices words they do not take.
    inline std::vector<std::string> refusedValues(const ParameterDomain &d)
    {
        using Kind = ParameterDomain::Kind;
        if (d.kind == Kind::Text)
            return {};
        if (d.kind == Kind::Boolean)
            return {"banana", "2", "abc"};
        if (d.kind == Kind::Choice)
            return {"banana"};
        std::vector<std::string> values;
        const double step = d.kind == Kind::Integer ? 1.0 : std::max(1e-3, 1e-3 * (d.upper - d.lower));
        if (d.lowerExcluded)
            values.push_back(exactText(d.lower));
        else if (std::isfinite(d.lower - step) && d.lower - step != d.lower)
            values.push_back(exactText(d.lower - step));
        if (std::isfinite(d.upper + step) && d.upper + step != d.upper)
            values.push_back(exactText(d.upper + step));
        if (d.kind == Kind::Integer)
            values.push_back(exactText(lowestAllowed(d) + 0.5));
        values.push_back("abc");
        return values;
    }
} // namespace crplan::test
