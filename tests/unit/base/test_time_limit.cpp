// TimeLimit: the longest time limit crplan turns into an OMPL deadline (docs/planners.md §9).
#include "crplan/base/TimeLimit.hpp"

#include "crplan/core/Error.hpp"

#include "InputErrors.hpp"

#include <ompl/base/PlannerTerminationCondition.h>

#include <gtest/gtest.h>

#include <limits>

using namespace crplan;

TEST(TimeLimit, AYearIsAcceptedAndLongerNonPositiveOrNonNumbersAreNot)
{
    EXPECT_NO_THROW(checkTimeLimit(maxTimeLimit, "--time"));
    EXPECT_NO_THROW(checkTimeLimit(1e-6, "--time"));
    for (const double bad : {0.0, -1.0, maxTimeLimit * (1 + 1e-12), 9e9, 1e10, std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN()})
        test::expectInputError([bad] { checkTimeLimit(bad, "--time"); }, {"--time", "a year at most"});
}

TEST(TimeLimit, OmplsDeadlineForTheLongestLimitLiesInTheFuture)
{
    // From about 7e9 s OMPL's nanosecond deadline overflows into the past (tests/cli/test_cli_plan.cpp
    // has the planners that stopped at once); a year is far from it.
    EXPECT_FALSE(ompl::base::timedPlannerTerminationCondition(maxTimeLimit)());
}
