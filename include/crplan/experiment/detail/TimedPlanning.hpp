#pragma once
// The checks a plan makes, timed on the active PhaseClock (PhaseClock.hpp): decorators of the
// arm's validity checker, motion validator and goal that check exactly as the decorated ones do.
#include "crplan/base/ArmValidityChecker.hpp"
#include "crplan/base/EndpointGoal.hpp"

#include <ompl/base/MotionValidator.h>

namespace crplan::detail
{
    /// An ArmValidityChecker itself (the motion validator and the potential planners take it from the
    /// SpaceInformation as one), timing state checks and margin evaluations.
    class TimedValidityChecker : public ArmValidityChecker
    {
    public:
        /// Checks as `timed` does (same space information and collision world).
        explicit TimedValidityChecker(const ArmValidityChecker &timed);

        bool isValid(const ompl::base::State *state) const override;
        bool isValid(const ompl::base::State *state, double &dist) const override;
        double marginExcess(const ompl::base::State *state, double enough) const override;
    };

    /// Forwards to `inner` (the SpaceInformation's motion validator before it), timing each motion.
    class TimedMotionValidator : public ompl::base::MotionValidator
    {
    public:
        TimedMotionValidator(const ompl::base::SpaceInformationPtr &si, ompl::base::MotionValidatorPtr inner);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        ompl::base::MotionValidatorPtr inner_;
    };

    /// An EndpointGoal (the potential planners and the path-length heuristic need one), timing the
    /// goal samples and the reference search behind maxSampleCount().
    class TimedEndpointGoal : public EndpointGoal
    {
    public:
        using EndpointGoal::EndpointGoal;

        void sampleGoal(ompl::base::State *state) const override;
        unsigned int maxSampleCount() const override;
    };
} // namespace crplan::detail
