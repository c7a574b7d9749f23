#pragma once
// Drawing section shapes inside the Jones limits (SPEC §4) without rejection.
#include "crplan/JonesLimits.hpp"

#include <ompl/util/RandomNumbers.h>

namespace crplan
{
    /// How sections may bend: any plane, or only the base frame's YZ plane (φ = ±π/2).
    enum class Motion
    {
        Spatial,
        PlanarYZ
    };

    /// Uniform in s, uniform in φ, then κ = κ_max(s, φ)·sqrt(u): given φ, (κ cos φ, κ sin φ) is
    /// spread like a uniform point of a thin wedge of the region {κ <= κ_max(s, φ)}. The region
    /// as a whole is not uniform in area: its boundary radius varies with φ. Planar: φ = ±π/2,
    /// κ uniform in [0, κ_max].
    SectionShape sampleSection(const JonesLimits &limits, ompl::RNG &rng, Motion motion = Motion::Spatial);

    /// One shape per section of the robot, all within limits.
    Shape sampleShape(const Robot &robot, ompl::RNG &rng, Motion motion = Motion::Spatial);
}  // namespace crplan
