#include "crplan/experiment/detail/TimedPlanning.hpp"

#include "crplan/experiment/detail/PhaseClock.hpp"

namespace crplan
{
    TimedValidityChecker::TimedValidityChecker(const ArmValidityChecker &timed)
        : ArmValidityChecker(timed)
    {
    }

    bool TimedValidityChecker::isValid(const ompl::base::State *state) const
    {
        const PhaseClock::Timed timed(CheckPhase::StateCheck);
        return ArmValidityChecker::isValid(state);
    }

    bool TimedValidityChecker::isValid(const ompl::base::State *state, double &dist) const
    {
        const PhaseClock::Timed timed(CheckPhase::StateCheck);
        return ArmValidityChecker::isValid(state, dist);
    }

    double TimedValidityChecker::marginExcess(const ompl::base::State *state, double enough) const
    {
        const PhaseClock::Timed timed(CheckPhase::StateCheck);
        return ArmValidityChecker::marginExcess(state, enough);
    }

    TimedMotionValidator::TimedMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                               ompl::base::MotionValidatorPtr inner)
        : ompl::base::MotionValidator(si)
        , inner_(std::move(inner))
    {
    }

    bool TimedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const PhaseClock::Timed timed(CheckPhase::MotionCheck);
        return inner_->checkMotion(s1, s2);
    }

    bool TimedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                           std::pair<ompl::base::State *, double> &lastValid) const
    {
        const PhaseClock::Timed timed(CheckPhase::MotionCheck);
        return inner_->checkMotion(s1, s2, lastValid);
    }

    void TimedEndpointGoal::sampleGoal(ompl::base::State *state) const
    {
        const PhaseClock::Timed timed(CheckPhase::GoalSampling);
        EndpointGoal::sampleGoal(state);
    }

    unsigned int TimedEndpointGoal::maxSampleCount() const
    {
        const PhaseClock::Timed timed(CheckPhase::GoalSampling);
        return EndpointGoal::maxSampleCount();
    }
} // namespace crplan
