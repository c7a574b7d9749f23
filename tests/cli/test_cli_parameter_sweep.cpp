// Issue #18's planner-parameter sweep: every parameter of every registered planner, set on
// `crplan plan` to each end of what it accepts (PlannerParameters) and to a value just outside,
// either plans within the time limit or exits 2; never a signal, never an internal error. One test
// per planner, so CTest runs them in parallel. Every refused value is checked in-process by
// tests/unit/planners/test_planner_parameters.cpp; here each parameter's first. Under the
// sanitizers (CRPLAN_SANITIZED=1) each parameter is set to one end only: a number's lowest value,
// a boolean's other value, a choice's first.
#include "CliRunner.hpp"
#include "ParameterValues.hpp"

#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/scene/DataDirectories.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>

using namespace crplan;
using Kind = ParameterDomain::Kind;

namespace
{
    bool sanitized()
    {
        return std::getenv("CRPLAN_SANITIZED") != nullptr;
    }

    std::vector<std::string> endsToRun(const ParameterDomain &d, const std::string &current)
    {
        const std::vector<std::string> ends = test::domainEnds(d);
        if (!sanitized() || ends.empty())
            return ends;
        if (d.kind == Kind::Boolean)
            return {current == "1" ? "0" : "1"};
        return {ends.front()};
    }

    struct Outcome
    {
        test::CliResult result;
        double seconds{0.0};
    };

    /// One leg, no shortcutting: the parameter, not the path, is under test.
    Outcome planWith(const std::string &planner, const std::string &key, const std::string &value)
    {
        const auto started = std::chrono::steady_clock::now();
        Outcome o;
        o.result = test::runCrplan({"plan", bundledFile("octarm6_pipe_planar.yaml"), "--planner", planner, "--set",
                                    key + "=" + value, "--time", "0.1", "--seed", "1", "--no-waypoints",
                                    "--no-simplify"});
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
    // Loading the scene, re-validating, measuring and OMPL's own bookkeeping around a 0.1 s leg on a
    // busy machine; the overruns this guards against took 30 s and more.
    const double allowed = sanitized() ? 60.0 : 5.0;
    const auto defaults = plannerDefaults(planner);
    for (const auto &[key, domain] : plannerDomains(planner))
    {
        for (const std::string &value : endsToRun(domain, defaults.at(key)))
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
        const std::vector<std::string> refused = test::refusedValues(domain);
        if (sanitized() || refused.empty())
            continue;
        SCOPED_TRACE(planner + " " + key + "=" + refused.front());
        const Outcome o = planWith(planner, key, refused.front());
        EXPECT_EQ(o.result.exitCode, 2) << o.result.describe();
        EXPECT_NE(o.result.err.find("parameter " + key + " = '" + refused.front() + "'"), std::string::npos)
            << o.result.describe();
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
