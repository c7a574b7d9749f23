#pragma once
// A geometric check of the arm's body against obstacles, on the backbone samples of docs/kinematics.md §2-3
// (no capsules between them; `margin` covers the gaps). Independent of the collision engine, it
// validates configurations by construction (bundled scenes, tests).
#include "crplan/core/BackboneSampler.hpp"
#include "crplan/scene/Scene.hpp"

#include <optional>

namespace crplan
{
    /// The first backbone sample closer than its section's radius + margin to an obstacle.
    struct BodyContact
    {
        std::size_t obstacle{0}; ///< index into the obstacle list
        std::size_t sample{0};   ///< index into Backbone::points (0 = base origin)
        unsigned section{0};     ///< owning section
    };

    /// Checks every sample of `sampler` against every obstacle with ObstacleGeometry's isClear.
    std::optional<BodyContact> findBodyContact(const Robot &robot, const std::vector<Obstacle> &obstacles,
                                               const Shape &shape, double margin,
                                               const BackboneSampler &sampler = BackboneSampler());
} // namespace crplan
