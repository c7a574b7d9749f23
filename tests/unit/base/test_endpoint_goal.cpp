#include "Planning.hpp"

#include "crplan/base/EndpointGoal.hpp"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

namespace crplan
{
    namespace
    {
        /// The first goal state a fresh goal of the pipe scene samples after OMPL is seeded with `seed`.
        Shape firstSampleAfterSeeding(const PlanningContext &context, std::uint_fast32_t seed)
        {
            // Seeding after the first generator was made logs an error; it still reseeds the
            // generator that seeds every generator made later, which is what this relies on.
            const auto level = ompl::msg::getLogLevel();
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(seed);
            ompl::msg::setLogLevel(level);
            const auto &si = context.spaceInformation();
            const EndpointGoal goal(si, context.scene().goal.xyz, context.scene().goalTolerance);
            ompl::base::ScopedState<> state(si);
            goal.sampleGoal(state.get());
            return context.space()->toShape(state.get());
        }

        bool sameShape(const Shape &a, const Shape &b)
        {
            for (std::size_t i = 0; i < a.size(); ++i)
                if (a[i].s != b[i].s || a[i].kappa != b[i].kappa || a[i].phi != b[i].phi)
                    return false;
            return a.size() == b.size();
        }
    } // namespace

    // A process that plans twice with the same seed (the Python module, a library user) must get the
    // same goal samples twice: the goal's generator may not carry on from an earlier goal's.
    TEST(EndpointGoalSeeding, SameSeedSameSamplesWithinOneProcess)
    {
        const auto context = test::contextFor("octarm6_pipe.yaml");
        const Shape first = firstSampleAfterSeeding(*context, 42);
        const Shape again = firstSampleAfterSeeding(*context, 42);
        const Shape other = firstSampleAfterSeeding(*context, 43);
        EXPECT_TRUE(sameShape(first, again));
        EXPECT_FALSE(sameShape(first, other));
    }
} // namespace crplan
