#pragma once
// Proven bounds on one motion of the motion model (docs/motion-model.md §2-3): how fast any point of
// the body can move while the arm goes from one shape to another, and whether the Jones limits hold
// all along the way. They turn a few clearances into a certificate for the whole continuous motion
// (conservative advancement, ConservativeAdvancement.hpp).
#include "crplan/core/ActuatorInterpolation.hpp"
#include "crplan/core/Robot.hpp"

namespace crplan
{
    /// For the motion q(t), t ∈ [0, 1], from `from` to `to` under `interpolation`: no backbone point
    /// moves faster than pointRate() (cm per unit t), and no body capsule's sagitta allowance
    /// (docs/kinematics.md §3) changes faster than sagittaRate(). The body's clearance to anything
    /// fixed therefore changes by at most clearanceRate() per unit t (docs/motion-model.md §3).
    class MotionBound
    {
    public:
        /// `from` and `to` hold one shape per section of `robot`, finite; `samplesPerSection` is
        /// the body's m (BodyOptions).
        MotionBound(const Robot &robot, MotionMode motion, ShapeInterpolation interpolation, const SectionShape *from,
                    const SectionShape *to, unsigned samplesPerSection);

        double pointRate() const { return pointRate_; }
        double sagittaRate() const { return sagittaRate_; }
        double clearanceRate() const { return pointRate_ + sagittaRate_; }

    private:
        double pointRate_{0.0};
        double sagittaRate_{0.0};
    };

    /// Every shape of the motion from `from` to `to` (both within their limits) is within the Jones
    /// limits: always for actuator lengths (a box in length space); for the bending vector each
    /// actuator length is a quadratic in t whose extreme is checked in closed form
    /// (docs/motion-model.md §2).
    bool limitsHoldAlong(const Robot &robot, MotionMode motion, ShapeInterpolation interpolation,
                         const SectionShape *from, const SectionShape *to);
} // namespace crplan
