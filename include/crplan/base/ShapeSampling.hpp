#pragma once
// Drawing section shapes inside the Jones limits (docs/jones-limits.md) without rejection.
#include "crplan/core/JonesLimits.hpp"
#include "crplan/core/MotionMode.hpp"

#include <ompl/util/RandomNumbers.h>

namespace crplan
{
    /// Uniform in s, uniform in φ, then κ = κ_max(s, φ)·sqrt(u): given φ, (κ cos φ, κ sin φ) is
    /// spread like a uniform point of a thin wedge of the region {κ <= κ_max(s, φ)}. The region
    /// as a whole is not uniform in area: its boundary radius varies with φ. Planar: φ = ±π/2,
    /// κ uniform in [0, κ_max].
    SectionShape sampleSection(const JonesLimits &limits, ompl::RNG &rng, MotionMode motion = MotionMode::Spatial);

    /// One shape per section of the robot, all within limits.
    Shape sampleShape(const Robot &robot, ompl::RNG &rng, MotionMode motion = MotionMode::Spatial);
}  // namespace crplan
