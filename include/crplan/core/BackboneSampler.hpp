#pragma once
// Points along the arm's backbone (docs/kinematics.md §2-3 "Sampling the body"): the chain from the base origin
// through m arc samples per section (t = 1/m … 1) and the dead length's midpoint and end.
#include "crplan/core/Kinematics.hpp"

#include <vector>

namespace crplan
{
    class SampleBatch; ///< core/detail: a batch of sibling sections' samples, lane by lane

    struct Backbone
    {
        /// points[0] is the base origin; points[k], k >= 1, belongs to section[k].
        Points points;
        std::vector<unsigned> section;

        std::size_t segments() const { return points.empty() ? 0 : points.size() - 1; }
    };

    /// How far the arc of `shape` strays from the chords between its samples, each spanning
    /// Δσ = s / samplesPerSection of it: the sagitta (1 − cos(κΔσ/2)) / κ, written 2·sin²(κΔσ/4) / κ
    /// so that it goes to 0 with κ (docs/kinematics.md §3 "A conservative body"). Every point of
    /// that arc piece lies within it of its chord (also past a half turn, where it is the distance
    /// to the chord's midpoint), so a capsule grown by it holds the arc's tube.
    double arcChordSagitta(const SectionShape &shape, unsigned samplesPerSection);

    class BackboneSampler
    {
    public:
        explicit BackboneSampler(unsigned samplesPerSection = 16);

        unsigned samplesPerSection() const { return m_; }
        /// Points per section including the two dead-length points.
        unsigned pointsPerSection() const { return m_ + 2; }

        /// Fills `out` (reusing its storage) with the backbone of `shape`; `bends` (optional) are
        /// the shapes' bends as the IK gave them.
        void sample(const Robot &robot, const SectionShape *shape, Backbone &out,
                    const SectionBend *bends = nullptr) const;
        /// InputError unless one shape per section is given.
        Backbone sample(const Robot &robot, const Shape &shape) const;

        /// The pointsPerSection() samples of one section (arc samples, then the dead length's
        /// midpoint and end) into `out`, the section starting at `frame`, which is then advanced to
        /// the next section's base. sample() is this, section after section, from the robot's base.
        void sampleSection(const SectionShape &shape, double deadLength, Frame &frame, Eigen::Vector3d *out) const;
        /// The same with the shape's bend given (as the IK returns it), saving its trigonometry.
        void sampleSection(const SectionShape &shape, const SectionBend &bend, double deadLength, Frame &frame,
                           Eigen::Vector3d *out) const;
        /// The same samples from the section's base `frame`, which is left as it is: for callers
        /// that know the next section's frame otherwise (the IK's), or need none.
        void sampleSectionAt(const SectionShape &shape, const SectionBend &bend, double deadLength,
                             const Frame &frame, Eigen::Vector3d *out) const;
        /// sampleSectionAt for `lanes` (at most SampleBatch::kMaxLanes) sections from one base
        /// `frame`, side by side: lane l is shapes[l] with bends[l] (lanes ≥ 1). `out` (of
        /// pointsPerSection() + 1 points) gets frame.p as point 0 and the samples after it; they
        /// are sampleSectionAt's to the bit (one code, for one lane and for four). Each lane's
        /// sagitta (arcChordSagitta) and the m arc segments are set in `out` too.
        void sampleSections(const SectionShape *shapes, const SectionBend *bends, std::size_t lanes,
                            double deadLength, const Frame &frame, SampleBatch &out) const;

    private:
        unsigned m_;
    };
}  // namespace crplan
