// Choosing the active sections with the four selection buttons (docs/teleoperation.md §8).
#include "crplan/teleop/SectionSelection.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace crplan
{
    namespace
    {
        ActiveSections press(std::vector<SelectionButton> buttons, std::size_t sections = 3)
        {
            ActiveSections active;
            for (const SelectionButton button : buttons)
                active = select(active, button, sections);
            return active;
        }

        void expectRun(const ActiveSections &active, std::size_t first, std::size_t count)
        {
            EXPECT_EQ(active.first, first);
            EXPECT_EQ(active.count, count);
        }

        using B = SelectionButton;

        TEST(SectionSelection, StartsAtTheBaseSectionAlone)
        {
            expectRun(press({}), 0, 1);
        }

        TEST(SectionSelection, BaseMovesUpAndDownTheArmAndStopsAtItsEnds)
        {
            expectRun(press({B::BaseUp}), 1, 1);
            expectRun(press({B::BaseUp, B::BaseUp, B::BaseUp}), 2, 1);
            expectRun(press({B::BaseUp, B::BaseDown}), 0, 1);
            expectRun(press({B::BaseDown}), 0, 1);
        }

        TEST(SectionSelection, GrowAndShrinkTheRunFromTheBase)
        {
            expectRun(press({B::Grow}), 0, 2);
            expectRun(press({B::Grow, B::Grow, B::Grow}), 0, 3);
            expectRun(press({B::Grow, B::Grow, B::Shrink}), 0, 2);
            expectRun(press({B::Shrink}), 0, 1);
            expectRun(press({B::BaseUp, B::Grow, B::Grow}), 1, 2);
        }

        TEST(SectionSelection, MovingTheBaseKeepsTheRunOnTheArm)
        {
            // Sections 1-3 active, base up: 2-3.
            expectRun(press({B::Grow, B::Grow, B::BaseUp}), 1, 2);
            expectRun(press({B::Grow, B::Grow, B::BaseUp, B::BaseUp}), 2, 1);
            // Moving down keeps the count.
            expectRun(press({B::BaseUp, B::Grow, B::BaseDown}), 0, 2);
        }

        TEST(SectionSelection, RunContainsItsSections)
        {
            const ActiveSections active{1, 2};
            EXPECT_FALSE(active.contains(0));
            EXPECT_TRUE(active.contains(1));
            EXPECT_TRUE(active.contains(2));
            EXPECT_FALSE(active.contains(3));
        }

        TEST(SectionSelection, OneSectionArmCannotMove)
        {
            expectRun(press({B::BaseUp, B::Grow, B::BaseDown, B::Shrink}, 1), 0, 1);
        }
    } // namespace
} // namespace crplan
