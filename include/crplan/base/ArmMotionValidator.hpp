#pragma once
// OMPL motion validity: the states interpolated between two states (the space's interpolate(),
// docs/path-measures.md for ShapeStateSpace) are checked at a fixed resolution with the SpaceInformation's
// state validity checker.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

namespace crplan
{
    /// Spacing of the checked states along a motion, in the space's distance().
    class MotionResolution
    {
    public:
        /// A fraction of the space's maximum extent (OMPL's usual convention; 0.01 by default).
        static MotionResolution fractionOfExtent(double fraction);
        /// A fixed longest step.
        static MotionResolution maxStep(double step);

        /// The step for `space`; InputError unless the value is finite and > 0 (and, for a
        /// fraction, at most 1).
        double step(const ompl::base::StateSpace &space) const;

    private:
        MotionResolution(bool fraction, double value)
            : fraction_(fraction)
            , value_(value)
        {
        }
        bool fraction_;
        double value_;
    };

    /// Thread-safe: no state is kept between calls. OMPL's valid/invalid motion counters are left
    /// at 0 (plain integers: updating them from several threads would be a data race).
    class ArmMotionValidator : public ompl::base::MotionValidator
    {
    public:
        ArmMotionValidator(const ompl::base::SpaceInformationPtr &si,
                           MotionResolution resolution = MotionResolution::fractionOfExtent(0.01));

        /// Number of steps a motion is cut into: ceil(distance / step), at least 1. The states at
        /// i/steps, i = 1 … steps, are checked (s1 is assumed valid, as OMPL does).
        unsigned steps(const ompl::base::State *s1, const ompl::base::State *s2) const;

        /// s2 first, then the inner states in bisection order (a collision is found early).
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        /// In order from s1; on failure lastValid.second is the fraction of the last valid state
        /// checked (0: s1) and lastValid.first, when given, receives that state.
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        double step_;
    };
} // namespace crplan
