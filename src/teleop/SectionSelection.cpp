#include "crplan/teleop/SectionSelection.hpp"

#include "crplan/core/Error.hpp"

#include <algorithm>

namespace crplan
{
    ActiveSections select(ActiveSections current, SelectionButton button, std::size_t sectionCount)
    {
        if (sectionCount == 0)
            throw InputError("section selection: the arm has no sections");
        switch (button)
        {
        case SelectionButton::BaseUp:
            if (current.first + 1 < sectionCount)
            {
                ++current.first;
                current.count = std::min(current.count, sectionCount - current.first);
            }
            break;
        case SelectionButton::BaseDown:
            if (current.first > 0)
                --current.first;
            break;
        case SelectionButton::Grow:
            if (current.first + current.count < sectionCount)
                ++current.count;
            break;
        case SelectionButton::Shrink:
            if (current.count > 1)
                --current.count;
            break;
        }
        return current;
    }
} // namespace crplan
