#pragma once
// Certified motions of the motion model (docs/motion-model.md §4): MotionBound's proven displacement
// bound and the Jones limits along the way, with conservative advancement over margin excesses.
// The one certificate behind the planners' motion validator and teleoperation's step guard.
#include "crplan/core/ConservativeAdvancement.hpp"
#include "crplan/core/MotionBound.hpp"

#include <functional>
#include <optional>

namespace crplan
{
    /// A shape's margin excess (MarginExcess): clearance − margin when valid, ≤ 0 when not; exact
    /// below `enough`, any value ≥ `enough` otherwise.
    using ShapeExcess = std::function<double(const SectionShape *shape, double enough)>;

    /// Holds references: `robot` must outlive it. Thread-safe when `excess` is.
    class MotionCertifier
    {
    public:
        MotionCertifier(const Robot &robot, MotionMode motion, ShapeInterpolation interpolation,
                        unsigned samplesPerSection, ShapeExcess excess, CertificationSettings settings = {});

        /// The whole continuous motion from `from` (valid) to `to` keeps the limits and the margin.
        bool certifies(const SectionShape *from, const SectionShape *to) const;
        /// certifiedPrefix (ConservativeAdvancement.hpp) of the motion: 1 when certifies(), else a
        /// fraction t up to which it is certified such that the motion from `from` to its shape at t
        /// certifies as a motion of its own (what a re-check of a planner's path sees); 0 where the
        /// limits break along a bending motion.
        double certifiedPrefix(const SectionShape *from, const SectionShape *to) const;

    private:
        /// The motion's clearance rate bound, or none when the limits break along it.
        std::optional<double> rate(const SectionShape *from, const SectionShape *to) const;
        MarginExcess along(const SectionShape *from, const SectionShape *to) const;
        /// The motion's shape at t into `out` (one entry per section).
        void shapeAt(const SectionShape *from, const SectionShape *to, double t, Shape &out) const;

        const Robot &robot_;
        MotionMode motion_;
        ShapeInterpolation interpolation_;
        unsigned samplesPerSection_;
        ShapeExcess excess_;
        CertificationSettings settings_;
    };
} // namespace crplan
