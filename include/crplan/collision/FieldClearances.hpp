#pragma once
// The body's per-obstacle clearances as the potentials read them when a scene has octomaps or
// meshes (docs/potentials.md §4.4): primitives in closed form, as CollisionWorld measures them,
// octomaps and meshes from their distance fields. Validity never uses it.
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/collision/DistanceField.hpp"

#include <limits>
#include <memory>
#include <vector>

namespace octomap
{
    class OcTree;
} // namespace octomap

namespace crplan
{
    class SampleBatch; ///< core/detail: a batch of sibling sections' samples, lane by lane
    namespace detail
    {
        class PrimitiveObstacle;
        class CapsuleChain; ///< collision/detail: the body as capsules
    } // namespace detail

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
        /// How far obstacle o's exact clearance e may exceed its field clearance c inside the
        /// grid: e ≤ max(0, c + contactSlack(o)) (the field's errors().under; 0 for a primitive,
        /// whose c is exact).
        double contactSlack(std::size_t o) const { return fields_[o] ? fields_[o]->errors().under : 0.0; }

        /// As CollisionWorld::lowerObstacleClearances: for each lane l of `batch`, the capsules
        /// between its consecutive points (radius `radius` plus batch.growth) lower
        /// out[l · obstacleCount() + o]. A field obstacle's capsule clearance is the least field
        /// distance at its two ends minus its radius: negative where the field sees the capsule
        /// reach into the obstacle (a closed form's clearance is at least 0).
        void lowerObstacleClearances(const SampleBatch &batch, double radius, double *out) const;
        /// The same clearances, and with them proven lower bounds on the exact ones (CollisionWorld's,
        /// docs/potentials.md §4.4 "Contact"): lane l's clearances are out[l · 2N + o] and its
        /// bounds out[l · 2N + N + o], N = obstacleCount(). A primitive's bound is its clearance.
        void lowerClearancesAndBounds(const SampleBatch &batch, double radius, double *out) const;

        /// A proven lower bound on the distance from the segment a–b (in the reach box) to every
        /// octomap and mesh obstacle, from their fields (+inf without any): docs/potentials.md §4.4 "Contact".
        double segmentBound(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const;
        /// Proven bounds on the clearance of `body`'s capsules (segments grown by their radii) from
        /// the octomaps and meshes, from their fields: what CollisionWorld::marginExcess needs far
        /// from them (docs/motion-model.md §4).
        struct Bounds
        {
            double lower{std::numeric_limits<double>::infinity()}; ///< +inf without fields
            double upper{std::numeric_limits<double>::infinity()};
        };
        Bounds bodyBounds(const detail::CapsuleChain &body) const;

        /// Whether the capsule a–b of radius r provably touches an octomap obstacle: a point of an
        /// occupied leaf within r of its segment, sought from its ends and middle towards lower
        /// field values (docs/potentials.md §4.4 "Contact"). False proves nothing.
        bool touchWitness(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double r) const;

    private:
        /// An octomap obstacle's leaves, for touchWitness.
        struct Map
        {
            std::shared_ptr<const octomap::OcTree> tree; ///< null for other obstacles
            Eigen::Isometry3d toMap{Eigen::Isometry3d::Identity()}; ///< world → map frame (before the scale)
            double scale{1.0};
        };

        /// Both of the above: the bounds at out[l · stride + N + o] when `withBounds`.
        void lowerClearances(const SampleBatch &batch, double radius, double *out, std::size_t stride,
                             bool withBounds) const;
        /// Per lane of `batch` (arrays of paddedLanes() entries): the least field distance at its
        /// arc points 0 … m (arc) and at its dead-length points m … end (dead), and the least over
        /// its capsules of a proven lower bound on the exact distance from the capsule's segment to
        /// the obstacle less the capsule's growth (bound).
        static void measureLanes(const DistanceField &field, const SampleBatch &batch, double *arc, double *dead,
                                 double *bound);

        std::vector<std::unique_ptr<const DistanceField>> fields_;  ///< per obstacle
        std::vector<std::unique_ptr<detail::PrimitiveObstacle>> primitives_; ///< the others, in closed form
        std::vector<DistanceFieldBuild> builds_;
        std::vector<Map> maps_; ///< per obstacle
    };

    /// Whether `world` has an obstacle with a distance field (an octomap or a mesh).
    bool usesDistanceFields(const CollisionWorld &world);
} // namespace crplan
