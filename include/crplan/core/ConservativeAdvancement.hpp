#pragma once
// Certifying a continuous motion from a few clearances (docs/motion-model.md §4): if the body's
// clearances beyond the margin at two configurations of a motion add up to more than the distance
// the body can move between them (MotionBound), nothing in between comes within the margin;
// otherwise the stretch is halved, until every piece is certified or a configuration on the way is
// found invalid.
#include <cstddef>
#include <functional>

namespace crplan
{
    /// The configuration at parameter t of the motion: a lower bound on its clearance minus the
    /// safety margin that is > 0 exactly when it is valid (≤ 0 outside the limits, or within the
    /// margin). Nothing beyond `enough` is needed (lets the clearance query prune); the nearer the
    /// bound is to the truth, the fewer stretches are halved.
    using MarginExcess = std::function<double(double t, double enough)>;

    struct CertificationSettings
    {
        /// cm: a stretch that is not certified and whose ends both come within this of the margin
        /// is refused rather than halved further (the motion grazes the margin; this bounds the
        /// depth of the halving).
        double resolution{1e-3};
        /// cm: added to every displacement, for the rounding of interpolated shapes.
        double slack{1e-9};
        /// Configurations evaluated for one motion at most; past it the motion is refused (a
        /// certified motion takes 8 to 20 on average on the bundled scenes, a few hugging a map
        /// thousands; this bounds one check's time, which a planner's termination condition cannot
        /// interrupt).
        std::size_t maxEvaluations{1u << 13};
        /// What a stretch end is asked (MarginExcess's `enough`) to cover `displacement`.
        double enough(double displacement) const { return displacement + slack; }
    };

    /// Whether the whole motion is certified: `rate` bounds how fast the clearance changes per unit
    /// t (MotionBound::clearanceRate), `start` and `end` are the excesses at t = 0 and t = 1.
    /// Stretches are examined coarse first, so a contact in the middle is found early.
    bool certifyMotion(double rate, double start, double end, const MarginExcess &excess,
                       const CertificationSettings &settings = {});

    /// The largest t* such that the motion over [0, t*] is certified and its configuration at t* is
    /// valid (t* = 1 when the whole motion is): stretches are certified from t = 0 on, in order.
    /// 0 when `start` ≤ 0. `end` ≤ 0 means the configuration at t = 1 is invalid.
    double certifiedPrefix(double rate, double start, double end, const MarginExcess &excess,
                           const CertificationSettings &settings = {});
} // namespace crplan
