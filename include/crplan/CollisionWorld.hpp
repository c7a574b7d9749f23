#pragma once
// Collision and clearance of the arm's body against a scene's obstacles (SPEC §2 body sampling,
// §5 clearance). The body is a chain of capsules between consecutive backbone samples.
#include "crplan/BackboneSampler.hpp"
#include "crplan/Scene.hpp"

#include <memory>

namespace crplan
{
    struct BodyOptions
    {
        unsigned samplesPerSection{16};  ///< m of SPEC §2 (the thesis' 16)
        bool selfCollision{false};       ///< non-adjacent sections against each other
    };

    /// All const queries are thread-safe (planners and benchmarks call them concurrently).
    class CollisionWorld
    {
    public:
        CollisionWorld(const Scene &scene, BodyOptions options = {});
        ~CollisionWorld();

        const Robot &robot() const;
        const BodyOptions &options() const;
        std::size_t obstacleCount() const;

        /// The body touches an obstacle (or itself, when enabled).
        bool inCollision(const SectionShape *shape) const;

        /// Minimum distance from the body's surface to any obstacle; 0 on contact.
        double clearance(const SectionShape *shape) const;

        /// Per-obstacle clearance (`out` has obstacleCount() entries), for eq. 56's per-obstacle terms.
        void obstacleClearances(const SectionShape *shape, double *out) const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace crplan
