#pragma once
// Which sections the stick drives (docs/teleoperation.md §8): a contiguous run from a base section.
#include <cstddef>

namespace crplan
{
    /// Sections first … first + count − 1 (0-based, counted from the arm's base).
    struct ActiveSections
    {
        std::size_t first{0};
        std::size_t count{1};

        bool contains(std::size_t section) const { return section >= first && section < first + count; }
    };

    /// The four selection buttons. Each press moves the run by one and is ignored where it would
    /// leave the arm: the base moves towards the tip (up) or the arm's base (down), keeping the run
    /// on the arm by shortening it if needed; the run grows towards the tip or shrinks to one section.
    enum class SelectionButton
    {
        BaseUp,
        BaseDown,
        Grow,
        Shrink
    };

    /// InputError unless the arm has a section (sectionCount ≥ 1).
    ActiveSections select(ActiveSections current, SelectionButton button, std::size_t sectionCount);
} // namespace crplan
