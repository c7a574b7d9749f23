#include "crplan/planners/PlannerParameters.hpp"

#include "crplan/core/Error.hpp"

#include <ompl/base/GenericParam.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <typeindex>

namespace crplan
{
    namespace
    {
        namespace og = ompl::geometric;
        using Kind = ParameterDomain::Kind;

        /// crplan's own range where OMPL's suggestion allows values OMPL rejects or crashes on
        /// (docs/planners.md §9).
        struct OwnRange
        {
            std::type_index planner;
            const char *parameter;
            double lower, upper;
            bool lowerExcluded;
            const char *reason;
        };

        const std::vector<OwnRange> &ownRanges()
        {
            // KPIECE's setup and setter throw below machine epsilon, not only at 0 (found by fuzz_planner_parameters).
            static constexpr double fractionLower = std::numeric_limits<double>::epsilon();
            static const char *const throwsOutside = "OMPL throws below machine epsilon and beyond 1";
            static const char *const fmtRadius =
                "a smaller radius leaves samples unconnected and OMPL crashes; FMT's guarantee needs > 1";
            static const char *const fmtSamples =
                "OMPL lists FMT's unconnected samples in quadratic time, so more samples outlast the time limit";
            static const char *const bitBatch =
                "BIT* draws a whole batch without looking at the time limit; 100000 samples take seconds";
            static const std::vector<OwnRange> table = {
                {typeid(og::KPIECE1), "border_fraction", fractionLower, 1.0, false, throwsOutside},
                {typeid(og::KPIECE1), "failed_expansion_score_factor", fractionLower, 1.0, false, throwsOutside},
                {typeid(og::KPIECE1), "min_valid_path_fraction", fractionLower, 1.0, false, throwsOutside},
                {typeid(og::BKPIECE1), "border_fraction", fractionLower, 1.0, false, throwsOutside},
                {typeid(og::BKPIECE1), "failed_expansion_score_factor", fractionLower, 1.0, false, throwsOutside},
                {typeid(og::BKPIECE1), "min_valid_path_fraction", fractionLower, 1.0, false, throwsOutside},
                {typeid(og::LBKPIECE1), "border_fraction", fractionLower, 1.0, false, throwsOutside},
                {typeid(og::LBKPIECE1), "min_valid_path_fraction", fractionLower, 1.0, false, throwsOutside},
                {typeid(og::FMT), "radius_multiplier", 1.0, 50.0, false, fmtRadius},
                {typeid(og::BFMT), "radius_multiplier", 1.0, 50.0, false, fmtRadius},
                {typeid(og::FMT), "num_samples", 10.0, 10000.0, false, fmtSamples},
                {typeid(og::BITstar), "samples_per_batch", 1.0, 10000.0, false, bitBatch},
                {typeid(og::ABITstar), "samples_per_batch", 1.0, 10000.0, false, bitBatch},
            };
            return table;
        }

        /// A boolean parameter that is only safe with one of some others on (docs/planners.md §9).
        struct Requirement
        {
            std::type_index planner;
            const char *parameter;
            std::vector<const char *> anyOf;
            const char *reason;
        };

        const std::vector<Requirement> &requirements()
        {
            static const std::vector<Requirement> table = {
                {typeid(og::RRTstar), "ordered_sampling", {"informed_sampling", "sample_rejection"},
                 "OMPL crashes ordering samples it neither rejects nor draws from the informed set"},
            };
            return table;
        }

        template <typename T> bool declaredAs(const ompl::base::GenericParam &param)
        {
            return dynamic_cast<const ompl::base::SpecificParam<T> *>(&param) != nullptr;
        }

        /// The whole range of the number type T, if the parameter is declared with it.
        template <typename T> std::optional<ParameterDomain> numberAs(const ompl::base::GenericParam &param, Kind kind)
        {
            if (!declaredAs<T>(param))
                return std::nullopt;
            const double lowest = double(std::numeric_limits<T>::lowest());
            const double largest = double(std::numeric_limits<T>::max());
            return ParameterDomain{kind, lowest, largest, false, {}, {}};
        }

        /// The type's own range: every value the setter can receive.
        ParameterDomain declaredDomain(const ompl::base::GenericParam &param)
        {
            if (declaredAs<bool>(param))
                return {Kind::Boolean, 0.0, 1.0, false, {}, {}};
            for (const auto &number :
                 {numberAs<int>(param, Kind::Integer), numberAs<unsigned>(param, Kind::Integer),
                  numberAs<long>(param, Kind::Integer), numberAs<unsigned long>(param, Kind::Integer),
                  numberAs<long long>(param, Kind::Integer), numberAs<unsigned long long>(param, Kind::Integer),
                  numberAs<float>(param, Kind::Real), numberAs<double>(param, Kind::Real)})
                if (number)
                    return *number;
            return {}; // text, or a type OMPL's lexical_cast reads itself
        }

        bool readNumber(const std::string &text, double &value)
        {
            const char *end = text.data() + text.size();
            const auto [stop, error] = std::from_chars(text.data(), end, value);
            return error == std::errc() && stop == end && !std::isnan(value);
        }

        std::vector<std::string> split(const std::string &text, char separator)
        {
            std::vector<std::string> parts;
            std::string::size_type from = 0;
            for (auto at = text.find(separator); at != std::string::npos; at = text.find(separator, from))
            {
                parts.push_back(text.substr(from, at - from));
                from = at + 1;
            }
            parts.push_back(text.substr(from));
            return parts;
        }

        /// OMPL's range suggestion (GenericParam::rangeSuggestion_): "first:last" or "first:step:last"
        /// for numbers, "a,b,c" for a choice. A step is a hint for a GUI's slider, not a rule.
        void applySuggestion(const std::string &suggestion, ParameterDomain &domain)
        {
            if (suggestion.empty())
                return;
            if (domain.kind == Kind::Text && suggestion.find(',') != std::string::npos)
            {
                domain.kind = Kind::Choice;
                domain.choices = split(suggestion, ',');
                return;
            }
            const std::vector<std::string> ends = split(suggestion, ':');
            double first = 0.0, last = 0.0;
            if ((domain.kind == Kind::Integer || domain.kind == Kind::Real) && ends.size() >= 2 &&
                readNumber(ends.front(), first) && readNumber(ends.back(), last) && first <= last)
            {
                domain.lower = std::max(domain.lower, first);
                domain.upper = std::min(domain.upper, last);
            }
        }

        void applyOwnRange(const ompl::base::Planner &planner, const std::string &key, ParameterDomain &domain)
        {
            for (const OwnRange &n : ownRanges())
                if (n.planner == std::type_index(typeid(planner)) && key == n.parameter)
                {
                    domain.lower = n.lower;
                    domain.upper = n.upper;
                    domain.lowerExcluded = n.lowerExcluded;
                    domain.reason = n.reason;
                }
        }

        std::string number(double value)
        {
            std::ostringstream out;
            out.precision(15);
            out << value;
            return out.str();
        }

        std::string joined(const std::vector<std::string> &items)
        {
            std::ostringstream out;
            for (const auto &item : items)
                out << (out.tellp() > 0 ? ", " : "") << item;
            return out.str();
        }

        bool readInteger(const std::string &text, double &value)
        {
            long long integer = 0;
            const char *end = text.data() + text.size();
            const auto [stop, error] = std::from_chars(text.data(), end, integer);
            value = double(integer);
            return error == std::errc() && stop == end;
        }

        bool within(const ParameterDomain &domain, double value)
        {
            const bool aboveLower = domain.lowerExcluded ? value > domain.lower : value >= domain.lower;
            return aboveLower && value <= domain.upper;
        }

        /// `text` as the planner reads it, if the domain allows it.
        std::optional<std::string> accepted(const ParameterDomain &domain, const std::string &text)
        {
            double value = 0.0;
            switch (domain.kind)
            {
            case Kind::Boolean:
                if (text == "1" || text == "true")
                    return "1";
                if (text == "0" || text == "false")
                    return "0";
                return std::nullopt;
            case Kind::Integer:
                return readInteger(text, value) && within(domain, value) ? std::optional(text) : std::nullopt;
            case Kind::Real:
                return readNumber(text, value) && within(domain, value) ? std::optional(text) : std::nullopt;
            case Kind::Choice:
                for (const auto &choice : domain.choices)
                    if (text == choice)
                        return text;
                return std::nullopt;
            case Kind::Text:
                return text;
            }
            return std::nullopt;
        }

        std::string knownParameters(const ompl::base::Planner &planner)
        {
            std::vector<std::string> names;
            planner.params().getParamNames(names);
            return joined(names);
        }

        void checkRequirements(const ompl::base::Planner &planner)
        {
            const auto &params = planner.params();
            const auto on = [&params](const char *key)
            {
                std::string value;
                return params.getParam(key, value) && value == "1";
            };
            for (const Requirement &r : requirements())
            {
                if (r.planner != std::type_index(typeid(planner)) || !on(r.parameter))
                    continue;
                bool met = false;
                std::vector<std::string> others;
                for (const char *other : r.anyOf)
                {
                    met = met || on(other);
                    others.emplace_back(other);
                }
                if (!met)
                    throw InputError("planner " + planner.getName() + ": parameter " + r.parameter +
                                     " = 1 needs one of " + joined(others) + " = 1 (" + r.reason + ")");
            }
        }
    } // namespace

    std::string ParameterDomain::describe() const
    {
        switch (kind)
        {
        case Kind::Boolean:
            return "0, 1, true or false";
        case Kind::Integer:
            return "an integer from " + number(lower) + " to " + number(upper);
        case Kind::Real:
            return std::string("a number in ") + (lowerExcluded ? "(" : "[") + number(lower) + ", " + number(upper) +
                   "]";
        case Kind::Choice:
            return "one of " + joined(choices);
        case Kind::Text:
            return "any text";
        }
        return "";
    }

    ParameterDomain parameterDomain(const ompl::base::Planner &planner, const std::string &key)
    {
        const ompl::base::GenericParamPtr &param = planner.params().getParam(key);
        if (!param)
            throw InputError("planner " + planner.getName() + " has no parameter '" + key +
                             "' (known: " + knownParameters(planner) + ")");
        ParameterDomain domain = declaredDomain(*param);
        applySuggestion(param->getRangeSuggestion(), domain);
        applyOwnRange(planner, key, domain);
        return domain;
    }

    void setPlannerParameters(ompl::base::Planner &planner, const std::map<std::string, std::string> &values)
    {
        for (const auto &[key, value] : values)
        {
            const ParameterDomain domain = parameterDomain(planner, key);
            const std::optional<std::string> text = accepted(domain, value);
            const std::string where = "planner " + planner.getName() + ": parameter " + key + " = '" + value + "'";
            if (!text)
                throw InputError(where + ": expected " + domain.describe() +
                                 (domain.reason.empty() ? "" : " (" + domain.reason + ")"));
            bool set = false;
            std::string why;
            try
            {
                set = planner.params().setParam(key, *text);
            }
            catch (const std::exception &e) // the planner's own setter refuses it
            {
                why = std::string(": ") + e.what();
            }
            if (!set)
                throw InputError(where + " rejected" + why);
        }
        checkRequirements(planner);
    }

    std::map<std::string, std::string> plannerParameters(const ompl::base::Planner &planner)
    {
        std::map<std::string, std::string> out;
        planner.params().getParams(out);
        return out;
    }
} // namespace crplan
