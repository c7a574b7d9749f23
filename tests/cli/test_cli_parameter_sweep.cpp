// Issue #18's planner-parameter sweep: every parameter of every registered planner, set on
// `crplan plan` to the ends of what it accepts (PlannerParameters) and to values it does not, either
// plans within the time limit or exits 2 naming the parameter; never a signal, never an internal
// error. One test per planner, so CTest runs them in parallel. Under the sanitizers
// (CRPLAN_SANITIZED=1) each parameter gets one value only: a number's lower end, a boolean's other
// value, a choice's first; the unit tests reject the bad values in-process.
#include "CliRunner.hpp"

#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>

using namespace crplan;
using Kind = ParameterDomain::Kind;

namespace
{
    bool sanitized()
    {
        return std::getenv("CRPLAN_SANITIZED") != nullptr;
    }

    std::string exact(double value)
    {
        std::ostringstream out;
        out.precision(17);
        out << value;
        return out.str();
    }

    /// An allowed value just inside an excluded end.
    double justAbove(const ParameterDomain &d)
    {
        return d.lowerExcluded ? d.lower + 1e-6 * (d.upper - d.lower) : d.lower;
    }

    std::vector<std::string> allowedEnds(const ParameterDomain &d, const std::string &current)
    {
        switch (d.kind)
        {
        case Kind::Boolean:
            return sanitized() ? std::vector<std::string>{current == "1" ? "0" : "1"}
                               : std::vector<std::string>{"0", "1"};
        case Kind::Integer:
        case Kind::Real:
            if (sanitized())
                return {exact(justAbove(d))};
            return {exact(justAbove(d)), exact(d.upper)};
        case Kind::Choice:
            return sanitized() ? std::vector<std::string>{d.choices.front()} : d.choices;
        case Kind::Text:
            return {};
        }
        return {};
    }

    /// Values outside the domain: past each finite end (where a double can say so) and malformed ones.
    std::vector<std::string> refusedValues(const ParameterDomain &d)
    {
        if (sanitized() || d.kind == Kind::Text)
            return {};
        if (d.kind == Kind::Boolean)
            return {"banana", "2"};
        if (d.kind == Kind::Choice)
            return {"banana"};
        std::vector<std::string> values{"abc"};
        const double step = d.kind == Kind::Integer ? 1.0 : std::max(1e-3, 1e-3 * (d.upper - d.lower));
        if (d.lowerExcluded)
            values.push_back(exact(d.lower));
        else if (std::isfinite(d.lower - step) && d.lower - step != d.lower)
            values.push_back(exact(d.lower - step));
        if (std::isfinite(d.upper + step) && d.upper + step != d.upper)
            values.push_back(exact(d.upper + step));
        if (d.kind == Kind::Integer)
            values.push_back(exact(justAbove(d) + 0.5));
        return values;
    }

    struct Outcome
    {
        test::CliResult result;
        double seconds{0.0};
    };

    constexpr double timeLimit = 0.2;

    Outcome planWith(const std::string &planner, const std::string &key, const std::string &value)
    {
        const auto started = std::chrono::steady_clock::now();
        Outcome o;
        o.result = test::runCrplan({"plan", bundledFile("octarm6_pipe_planar.yaml"), "--planner", planner, "--set",
                                    key + "=" + value, "--time", exact(timeLimit), "--seed", "1", "--no-waypoints"});
        o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return o;
    }

    class CliParameterSweep : public testing::TestWithParam<std::string>
    {
    };
} // namespace

TEST_P(CliParameterSweep, EveryParameterRunsWithinTheTimeLimitOrExitsTwo)
{
    const std::string planner = GetParam();
    // Loading the scene, the path's measures and OMPL's own bookkeeping around a 0.2 s leg; the issue's
    // overruns took 30 s and more.
    const double allowed = sanitized() ? 60.0 : 5.0;
    const auto defaults = plannerDefaults(planner);
    for (const auto &[key, domain] : plannerDomains(planner))
    {
        for (const std::string &value : allowedEnds(domain, defaults.at(key)))
        {
            SCOPED_TRACE(planner + " " + key + "=" + value);
            const Outcome o = planWith(planner, key, value);
            const int code = o.result.exitCode;
            EXPECT_FALSE(o.result.signaled) << o.result.describe();
            // exact, approximate, failed, or bad input: a combination crplan refuses (RRTstar's
            // ordered_sampling alone) or one the scene does (a `full` neighbourhood in a planar scene).
            EXPECT_TRUE(code == 0 || code == 2 || code == 3 || code == 4) << o.result.describe();
            EXPECT_LT(o.seconds, allowed) << o.result.describe();
        }
        for (const std::string &value : refusedValues(domain))
        {
            SCOPED_TRACE(planner + " " + key + "=" + value);
            const Outcome o = planWith(planner, key, value);
            EXPECT_EQ(o.result.exitCode, 2) << o.result.describe();
            EXPECT_NE(o.result.err.find("parameter " + key + " = '" + value + "'"), std::string::npos)
                << o.result.describe();
        }
    }
}

INSTANTIATE_TEST_SUITE_P(EveryPlanner, CliParameterSweep,
                         testing::ValuesIn(
                             []
                             {
                                 std::vector<std::string> names;
                                 for (const auto &entry : plannerCatalogue())
                                     names.push_back(entry.name);
                                 return names;
                             }()),
                         [](const testing::TestParamInfo<std::string> &info) { return info.param; });
