#pragma once
// Collision and clearance of the arm's body against a scene's obstacles (docs/kinematics.md §2-3 body sampling,
// §5 clearance). The body is a chain of capsules between consecutive backbone samples.
#include "crplan/core/BackboneSampler.hpp"
#include "crplan/core/MotionCertifier.hpp"
#include "crplan/scene/Scene.hpp"

#include <functional>
#include <memory>

namespace crplan
{
    class SampleBatch; ///< core/detail: a batch of sibling sections' samples, lane by lane
    class FieldClearances;

    struct BodyOptions
    {
        unsigned samplesPerSection{16};  ///< m of docs/kinematics.md §2-3 (the thesis' 16)
        /// Non-adjacent sections against each other: sections i and j with |i − j| ≥ 2 (adjacent
        /// sections share a joint and touch by construction; the segment joining a section to the
        /// previous one's dead-length end belongs to the later section).
        bool selfCollision{false};
        /// Closed-form segment distances for primitives and octomap voxels (exact, fast); false
        /// sends every obstacle through FCL. Meshes always go through FCL.
        bool analyticDistances{true};
        /// Build the octomaps' and meshes' distance fields with the world (distanceFields(), from
        /// the cache where it holds them), so that marginExcess() settles far-away configurations
        /// with their proven bounds instead of searching (docs/motion-model.md §4).
        bool fieldBounds{false};
    };

    /// All const queries are thread-safe (planners and benchmarks call them concurrently).
    /// A solid mesh (a closed one, unless the scene says `solid: false`) is solid as a box is: a body
    /// wholly inside it touches it, with clearance 0; an open mesh is a surface (environments/
    /// README.md "Meshes"). Contact is distance ≤ radius + the scene's safety margin, so inCollision() ⇔
    /// clearance() ≤ safetyMargin() (with margin 0: clearance() == 0).
    class CollisionWorld
    {
    public:
        /// Copies what it needs from `scene`; throws InputError naming a malformed obstacle.
        CollisionWorld(const Scene &scene, BodyOptions options = {});
        ~CollisionWorld();

        const Robot &robot() const;
        const BodyOptions &options() const;
        /// The scene's obstacles it was built from, in the scene's order (world coordinates), so that
        /// obstacle terms that need their descriptions (the thesis' axis distance, docs/potentials.md
        /// §4.2) can be had from the world alone (docs/planners.md §5).
        const std::vector<Obstacle> &obstacles() const;
        std::size_t obstacleCount() const;
        /// The scene's safety_margin (cm, ≥ 0): the least clearance a valid configuration exceeds.
        double safetyMargin() const;

        /// The body touches an obstacle (or itself, when enabled) or comes within safetyMargin() of one.
        bool inCollision(const SectionShape *shape) const;
        /// What a caller knows of a capsule of the body (segment a–b, radius r: its own grown by the
        /// safety margin) against the octomaps and meshes: proven clear of them (it does not come
        /// within r), proven to touch one, or neither (the exact test decides).
        enum class CapsuleKnown
        {
            Clear,
            Touches,
            Unknown
        };
        using CapsuleFilter = std::function<CapsuleKnown(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double r)>;
        /// inCollision(shape), testing octomaps only on the capsules `known` leaves Unknown (the
        /// potentials' fields settle the others, docs/potentials.md §4.4 "Contact"): the same
        /// answer, since the Clear ones are clear of them and a Touches one touches.
        bool inCollision(const SectionShape *shape, const CapsuleFilter &known) const;

        /// Minimum distance from the body's surface to any obstacle (or, when enabled, between
        /// non-adjacent sections' surfaces); 0 on contact; +inf when there is nothing to meet. The
        /// true distance, whatever the safety margin.
        double clearance(const SectionShape *shape) const;
        /// The same, exact where it is below `bound`; any value ≥ `bound` otherwise (the query stops
        /// early: docs/motion-model.md §4 needs only to know that the clearance is large enough).
        double clearance(const SectionShape *shape, double bound) const;
        /// A lower bound on clearance − safetyMargin() for a shape within the Jones limits (−inf
        /// outside them) that is > 0 ⇔ the shape is valid, and at least 1/1.25 of the true excess
        /// (or of `enough`, when that is less): the search stops early far from obstacles (a
        /// ShapeExcess for MotionCertifier, docs/motion-model.md §4). With options().fieldBounds,
        /// the fields' bound answers for the octomaps and meshes where it is within 1/4 of their
        /// excess (or of `enough`), so the bound is then at least 1/4 of the true excess. With
        /// options().selfCollision, the self gap counts by half its excess (two moving capsules).
        double marginExcess(const SectionShape *shape, double enough) const;

        /// Per-obstacle clearance (`out` has obstacleCount() entries), for eq. 56's per-obstacle terms.
        void obstacleClearances(const SectionShape *shape, double *out) const;

        /// Whether lowerObstacleClearances() is available (every obstacle has a closed form).
        bool measuresChains() const;

        /// Part of the body at a time: for each lane l of `batch`, the capsules between its
        /// consecutive points, of radius `radius` (the section's) plus batch.growth(j, l) (an arc
        /// chord's sagitta, as the whole body's capsules have it); lowers out[l · obstacleCount() + o] to obstacle o's
        /// clearance where that is smaller. Starting from +inf and taking every section's capsules
        /// (each from the previous section's last backbone point) gives obstacleClearances(). Only
        /// where measuresChains().
        void lowerObstacleClearances(const SampleBatch &batch, double radius, double *out) const;

        /// Clearance between the surfaces of non-adjacent sections (+inf with fewer than 3
        /// sections), whatever options().selfCollision says.
        double selfClearance(const SectionShape *shape) const;

        /// The distance fields of the world's octomaps and meshes for the potentials
        /// (FieldClearances.hpp), built (or read from the cache) on the first call and shared by
        /// every later one — also by processes forked after it; null when there are none.
        std::shared_ptr<const FieldClearances> distanceFields() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };

    /// `world`'s marginExcess as a ShapeExcess for MotionCertifier (`world` must outlive it).
    ShapeExcess marginExcessOf(const CollisionWorld &world);

    /// The certifier of `scene`'s motions under `interpolation` against `world` (built from `scene`),
    /// its body sampled as `world`'s: what teleoperation's step guard and `crplan trajectory` certify
    /// with (docs/motion-model.md §4). `scene` and `world` must outlive it.
    MotionCertifier sceneCertifier(const Scene &scene, const CollisionWorld &world, ShapeInterpolation interpolation);
}  // namespace crplan
