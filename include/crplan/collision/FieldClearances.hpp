#pragma once
// The body's per-obstacle clearances as the potentials read them when a scene has octomaps or
// meshes (docs/potentials.md §4.4): primitives in closed form, as CollisionWorld measures them,
// octomaps and meshes from their distance fields. Validity never uses it.
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/collision/DistanceField.hpp"

#include <limits>
#include <memory>
#include <vector>

namespace crplan
{
    class SampleBatch; ///< core/detail: a batch of sibling sections' samples, lane by lane
    class PrimitiveObstacle;

    /// How an obstacle's clearance c from lowerObstacleClearances bounds the exact one e
    /// (CollisionWorld's, docs/potentials.md §4.4 "Contact"): e ≥ min(c − clearSlack, certifiable)
    /// and e ≤ max(0, c + contactSlack). Closed forms are exact (0, 0, +inf).
    struct ClearanceBounds
    {
        double clearSlack{0.0};
        double contactSlack{0.0};
        double certifiable{std::numeric_limits<double>::infinity()};
    };

    /// Const queries are thread-safe.
    class FieldClearances
    {
    public:
        /// Builds (or reads from the cache) a field per octomap and mesh obstacle of `world`.
        explicit FieldClearances(const CollisionWorld &world, const DistanceFieldOptions &options = {});
        ~FieldClearances();

        std::size_t obstacleCount() const { return fields_.size(); }
        /// Obstacle o's field; null for a primitive.
        const DistanceField *field(std::size_t o) const { return fields_[o].get(); }
        /// How each field was had (index as field()); empty entries for primitives.
        const std::vector<DistanceFieldBuild> &builds() const { return builds_; }
        /// The largest field's error bound (0 without fields): DistanceField::errorBound().
        double errorBound() const;
        /// Obstacle o's ClearanceBounds: from its field's errors, the body's longest capsule and
        /// largest radius; exact for a primitive.
        const ClearanceBounds &bounds(std::size_t o) const { return bounds_[o]; }

        /// As CollisionWorld::lowerObstacleClearances: for each lane l of `batch`, the capsules
        /// between its consecutive points (radius `radius` plus batch.growth) lower
        /// out[l · obstacleCount() + o]. A field obstacle's capsule clearance is the least field
        /// distance at its two ends minus its radius: negative where the field sees the capsule
        /// reach into the obstacle (a closed form's clearance is at least 0).
        void lowerObstacleClearances(const SampleBatch &batch, double radius, double *out) const;

    private:
        /// Per lane of `batch`, the least field distance at its points first … end − 1
        /// (nearest[0 … paddedLanes()).
        static void nearestLanes(const DistanceField &field, const SampleBatch &batch, std::size_t first,
                                 std::size_t end, double *nearest);

        std::vector<std::unique_ptr<const DistanceField>> fields_;  ///< per obstacle
        std::vector<std::unique_ptr<PrimitiveObstacle>> primitives_; ///< the others, in closed form
        std::vector<DistanceFieldBuild> builds_;
        std::vector<ClearanceBounds> bounds_; ///< per obstacle
    };

    /// Whether `world` has an obstacle with a distance field (an octomap or a mesh).
    bool usesDistanceFields(const CollisionWorld &world);
} // namespace crplan
