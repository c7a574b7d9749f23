#include "crplan/core/Error.hpp"

namespace crplan
{
    const char *toString(IkFailure failure)
    {
        switch (failure)
        {
            case IkFailure::None:
                return "ok";
            case IkFailure::AtOrigin:
                return "end-point at the section's base (no unique arc: a full circle of any radius)";
            case IkFailure::OnNegativeAxis:
                return "end-point on the section's negative z axis (physically impossible)";
            case IkFailure::NonFinite:
                return "end-point coordinate is not finite (or too large to solve)";
        }
        return "unknown";
    }

    IkError::IkError(IkFailure failure, std::size_t section)
      : std::runtime_error("inverse kinematics, section " + std::to_string(section + 1) + ": " + toString(failure))
      , failure_(failure)
      , section_(section)
    {
    }
}  // namespace crplan
