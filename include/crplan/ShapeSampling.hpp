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

    /// Uniform in s, uniform in φ, and uniform in area over the disc-like region
    /// {(κ cos φ, κ sin φ) : κ <= κ_max(s, φ)} (κ = κ_max·sqrt(u)); planar: φ = ±π/2, κ uniform.
    SectionShape sampleSection(const JonesLimits &limits, ompl::RNG &rng, Motion motion = Motion::Spatial);

    /// One shape per section of the robot, all within limits.
    Shape sampleShape(const Robot &robot, ompl::RNG &rng, Motion motion = Motion::Spatial);
}  // namespace crplan
