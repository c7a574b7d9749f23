#pragma once
// The arm's body for one configuration (docs/kinematics.md §2-3 "Sampling the body"): a capsule around each
// segment between consecutive backbone points. Segment k runs from points[k] to points[k+1] and
// has the radius of the section owning points[k+1], so the first segment of each section starts at
// the previous section's dead-length end (the base origin for section 0). The capsules of a
// section's arc chords are grown by the chord's sagitta (arcChordSagitta, docs/kinematics.md §3
// "A conservative body"), so that they hold the true arc's tube; the dead length's are not.
#include "crplan/core/BackboneSampler.hpp"

#include <Eigen/Geometry>
#include <vector>

namespace crplan::detail
{
    class CapsuleChain
    {
    public:
        CapsuleChain(const Robot &robot, unsigned samplesPerSection);

        /// Re-samples the body of `shape` (robot.size() sections) and sets each capsule's radius;
        /// reuses storage.
        void update(const Robot &robot, const SectionShape *shape);

        std::size_t size() const { return radius_.size(); }
        const Eigen::Vector3d &start(std::size_t k) const { return backbone_.points[k]; }
        const Eigen::Vector3d &end(std::size_t k) const { return backbone_.points[k + 1]; }
        /// The section's radius, plus its sagitta for an arc chord: per capsule and configuration.
        double radius(std::size_t k) const { return radius_[k]; }
        unsigned section(std::size_t k) const { return backbone_.section[k + 1]; }

        /// Bounds of capsule k (the segment grown by its radius) and of the whole body.
        const Eigen::AlignedBox3d &box(std::size_t k) const { return boxes_[k]; }
        const Eigen::AlignedBox3d &bounds() const { return bounds_; }

        const Backbone &backbone() const { return backbone_; }

    private:
        BackboneSampler sampler_;
        std::vector<double> sectionRadius_; ///< the robot's, per section
        Backbone backbone_;
        std::vector<double> radius_;
        std::vector<Eigen::AlignedBox3d> boxes_;
        Eigen::AlignedBox3d bounds_;
    };
} // namespace crplan::detail
