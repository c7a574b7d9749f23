// The checked parameter layer (PlannerParameters): every planner's parameters read strictly by type,
// ranges from OMPL's suggestions and crplan's table, combinations that crash OMPL rejected; the
// values of issue #18's rows 1-4 among them.
#include "crplan/planners/PlannerRegistry.hpp"

#include "InputErrors.hpp"
#include "ParameterValues.hpp"
#include "Planning.hpp"

#include <gtest/gtest.h>

using namespace crplan;
using Kind = ParameterDomain::Kind;

namespace
{
    ompl::base::PlannerPtr plannerOnThePipe(const std::string &name)
    {
        static const PlanningContextPtr context = test::contextFor("octarm6_pipe_planar.yaml");
        return makePlanner(name, context->spaceInformation());
    }

    void expectRejected(const std::string &planner, const std::string &key, const std::string &value,
                        const std::string &allowed)
    {
        SCOPED_TRACE(planner + " " + key + "=" + value);
        test::expectInputError([&] { setPlannerParameters(*plannerOnThePipe(planner), {{key, value}}); },
                               {"planner " + planner, key, "'" + value + "'", allowed});
    }
} // namespace

TEST(PlannerParameters, DomainsComeFromTheDeclaredTypeAndOmplsSuggestion)
{
    const ParameterDomain flag = parameterDomain(*plannerOnThePipe("RRT"), "intermediate_states");
    EXPECT_EQ(flag.kind, Kind::Boolean);
    const ParameterDomain range = parameterDomain(*plannerOnThePipe("RRT"), "range"); // "0.:1.:10000."
    EXPECT_EQ(range.kind, Kind::Real);
    EXPECT_EQ(range.lower, 0.0);
    EXPECT_EQ(range.upper, 10000.0);
    EXPECT_FALSE(range.lowerExcluded);
    EXPECT_TRUE(range.reason.empty());
    const ParameterDomain degree = parameterDomain(*plannerOnThePipe("STRIDE"), "degree"); // unsigned, "2:20"
    EXPECT_EQ(degree.kind, Kind::Integer);
    EXPECT_EQ(degree.lower, 2.0);
    EXPECT_EQ(degree.upper, 20.0);
    const ParameterDomain attractive = parameterDomain(*plannerOnThePipe("greedy_potential"), "attractive");
    EXPECT_EQ(attractive.kind, Kind::Choice);
    EXPECT_EQ(attractive.choices, (std::vector<std::string>{"eq49", "eq50"}));
    // No suggestion: the type's own range.
    const ParameterDomain temperature = parameterDomain(*plannerOnThePipe("TRRT"), "init_temperature");
    EXPECT_EQ(temperature.kind, Kind::Real);
    EXPECT_EQ(temperature.upper, std::numeric_limits<double>::max());
    EXPECT_THROW(parameterDomain(*plannerOnThePipe("RRT"), "rnage"), InputError);
}

TEST(PlannerParameters, CrplansOwnRangesReplaceSuggestionsOmplRejectsOrCrashesIn)
{
    const ParameterDomain fraction = parameterDomain(*plannerOnThePipe("KPIECE1"), "min_valid_path_fraction");
    EXPECT_EQ(fraction.describe(), "a number in [2.22044604925031e-16, 1]");
    EXPECT_FALSE(fraction.reason.empty());
    EXPECT_EQ(parameterDomain(*plannerOnThePipe("BFMT"), "radius_multiplier").describe(), "a number in [1, 50]");
    EXPECT_EQ(parameterDomain(*plannerOnThePipe("FMT"), "num_samples").describe(), "an integer from 10 to 10000");
}

TEST(PlannerParameters, BooleansAreZeroOneTrueOrFalseOnly) // issue #18 row 4
{
    std::size_t booleans = 0;
    for (const auto &entry : plannerCatalogue())
        for (const auto &[key, domain] : plannerDomains(entry.name))
        {
            if (domain.kind != Kind::Boolean)
                continue;
            ++booleans;
            for (const char *bad : {"banana", "abc", "2", "", "-1", "yes", "TRUE", "1 "})
                expectRejected(entry.name, key, bad, "0, 1, true or false");
            for (const char *good : {"true", "false", "1", "0"})
            {
                // RRTstar's ordered_sampling needs a companion; tested below.
                std::map<std::string, std::string> values{{key, good}};
                if (entry.name == "RRTstar" && key == "ordered_sampling")
                    values["sample_rejection"] = good;
                EXPECT_NO_THROW(setPlannerParameters(*plannerOnThePipe(entry.name), values)) << entry.name << key;
            }
        }
    EXPECT_GE(booleans, 47u); // the campaign's count of OMPL's boolean parameters, plus crplan's own
    // OMPL reads 0 and 1 (some of BIT*'s options keep their value whatever is set, with a warning).
    const auto planner = plannerOnThePipe("RRT");
    for (const auto &[given, read] : {std::pair{"true", "1"}, {"false", "0"}, {"1", "1"}, {"0", "0"}})
    {
        setPlannerParameters(*planner, {{"intermediate_states", given}});
        EXPECT_EQ(plannerParameters(*planner).at("intermediate_states"), read) << given;
    }
}

// The refused values of tests/cli/test_cli_parameter_sweep.cpp, all of them, in-process.
TEST(PlannerParameters, EveryValuePastADomainsEndsIsRejectedNamingIt)
{
    std::size_t checked = 0;
    for (const auto &entry : plannerCatalogue())
        for (const auto &[key, domain] : plannerDomains(entry.name))
            for (const std::string &value : test::refusedValues(domain))
            {
                expectRejected(entry.name, key, value, domain.describe());
                ++checked;
            }
    EXPECT_GT(checked, 400u);
}

TEST(PlannerParameters, NumbersAreReadWhole)
{
    for (const char *bad : {"abc", "1x", "0.5", "1e9", "", " 5", "+5", "5 "})
        expectRejected("PRM", "max_nearest_neighbors", bad, "an integer from 8 to 1000");
    for (const char *bad : {"abc", "1x", "nan", "inf", "-inf", "1e999", "", " 5"})
        expectRejected("RRT", "range", bad, "a number in [0, 10000]");
    const auto planner = plannerOnThePipe("RRT");
    setPlannerParameters(*planner, {{"range", "2.5e1"}});
    EXPECT_EQ(std::stod(plannerParameters(*planner).at("range")), 25.0);
}

TEST(PlannerParameters, ValuesOmplAssertsThrowsOrOverrunsOnAreRejectedNamingTheRange) // issue #18 rows 1-3
{
    expectRejected("STRIDE", "degree", "0", "an integer from 2 to 20");
    expectRejected("STRIDE", "min_degree", "0", "an integer from 2 to 20");
    expectRejected("STRIDE", "degree", "-1", "an integer from 2 to 20");
    expectRejected("BFMT", "radius_multiplier", "0.5", "a number in [1, 50]");
    expectRejected("FMT", "radius_multiplier", "0.1", "a number in [1, 50]");
    expectRejected("SST", "range", "-1", "a number in [0.1, 100]");
    expectRejected("FMT", "num_samples", "100000000", "an integer from 10 to 10000");
    expectRejected("FMT", "num_samples", "-1", "an integer from 10 to 10000");
    for (const char *kpiece : {"KPIECE1", "BKPIECE1", "LBKPIECE1"})
        expectRejected(kpiece, "min_valid_path_fraction", "0", "a number in [2.22044604925031e-16, 1]");
    for (const char *kpiece : {"KPIECE1", "BKPIECE1"})
        expectRejected(kpiece, "failed_expansion_score_factor", "-1", "a number in [2.22044604925031e-16, 1]");
    for (const char *bit : {"BITstar", "ABITstar"})
        for (const char *batch : {"-1", "1000000"})
            expectRejected(bit, "samples_per_batch", batch, "an integer from 1 to 10000");
}

// fuzz_planner_parameters: KPIECE1 accepted failed_expansion_score_factor = 2e-300, then its setup()
// threw OMPL's "must be in the range (0,1]": OMPL's bound is machine epsilon, not 0.
TEST(PlannerParameters, KpieceFractionsBelowMachineEpsilonAreRejectedAndEpsilonSetsUp)
{
    const std::map<std::string, std::vector<const char *>> fractions = {
        {"KPIECE1", {"border_fraction", "failed_expansion_score_factor", "min_valid_path_fraction"}},
        {"BKPIECE1", {"border_fraction", "failed_expansion_score_factor", "min_valid_path_fraction"}},
        {"LBKPIECE1", {"border_fraction", "min_valid_path_fraction"}}};
    const std::string epsilon = "2.220446049250313e-16"; // std::numeric_limits<double>::epsilon()
    for (const auto &[planner, keys] : fractions)
        for (const char *key : keys)
        {
            SCOPED_TRACE(planner + " " + key);
            expectRejected(planner, key, "2e-300", "a number in [2.22044604925031e-16, 1]");
            const auto kpiece = plannerOnThePipe(planner);
            setPlannerParameters(*kpiece, {{key, epsilon}});
            EXPECT_NO_THROW(kpiece->setup());
        }
}

TEST(PlannerParameters, OrderedSamplingNeedsInformedOrRejectionSampling) // issue #18 row 1
{
    test::expectInputError([] { setPlannerParameters(*plannerOnThePipe("RRTstar"), {{"ordered_sampling", "1"}}); },
                           {"RRTstar", "ordered_sampling", "informed_sampling", "sample_rejection"});
    for (const char *companion : {"informed_sampling", "sample_rejection"})
        EXPECT_NO_THROW(
            setPlannerParameters(*plannerOnThePipe("RRTstar"), {{"ordered_sampling", "1"}, {companion, "true"}}));
    // InformedRRTstar always samples the informed set.
    EXPECT_NO_THROW(setPlannerParameters(*plannerOnThePipe("InformedRRTstar"), {{"ordered_sampling", "1"}}));
}

TEST(PlannerParameters, EveryNumbersDefaultIsInItsDomain)
{
    for (const auto &entry : plannerCatalogue())
    {
        const auto defaults = plannerDefaults(entry.name);
        for (const auto &[key, domain] : plannerDomains(entry.name))
        {
            SCOPED_TRACE(entry.name + " " + key);
            // OMPL declares the PRMs' neighbour count without a getter, so its "default" reads 0; the
            // TRRTs' cost threshold is inf by default (none), which OMPL cannot read back from text.
            const bool unreadable = (key == "max_nearest_neighbors" && entry.name.find("PRM") != std::string::npos) ||
                                    defaults.at(key) == "inf";
            if ((domain.kind != Kind::Integer && domain.kind != Kind::Real) || unreadable)
                continue;
            EXPECT_LE(domain.lower, domain.upper);
            EXPECT_NO_THROW(setPlannerParameters(*plannerOnThePipe(entry.name), {{key, defaults.at(key)}}));
        }
    }
}
