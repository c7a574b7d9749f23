#pragma once
// Whether a problem can be solved: a short, deterministic attempt with one planner.
#include "crplan/problems/ProblemManifest.hpp"
#include "crplan/scene/Scene.hpp"

#include <cstdint>
#include <string>

namespace crplan
{
    struct FeasibilitySettings
    {
        std::string planner{"RRTConnect"};
        /// The attempt stops after this many iterations of the planner's loop, so its outcome does
        /// not depend on the machine's speed; `seconds` only guards against a planner that hangs.
        unsigned iterations{20000};
        double seconds{5.0};
        bool enabled{true}; ///< false: every problem's feasibility is left unknown, nothing tried
    };

    /// Tries to plan from the scene's start to its goal with OMPL's samplers seeded by `seed`.
    Feasibility tryFeasibility(const Scene &scene, const FeasibilitySettings &settings, std::uint32_t seed);
} // namespace crplan
