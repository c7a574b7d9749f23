#include "crplan/experiment/detail/TimedPlanning.hpp"

#include "crplan/experiment/detail/PhaseClock.hpp"

namespace crplan
{
    detail::TimedValidityChecker::TimedValidityChecker(const ArmValidityChecker &timed)
        : ArmValidityChecker(timed)
    {
    }

    bool detail::TimedValidityChecker::isValid(const ompl::base::State *state) const
    {
        const detail::PhaseClock::Timed timed(detail::CheckPhase::StateCheck);
        return ArmValidityChecker::isValid(state);
    }

    bool detail::TimedValidityChecker::isValid(const ompl::base::State *state, double &dist) const
    {
        const detail::PhaseClock::Timed timed(detail::CheckPhase::StateCheck);
        return ArmValidityChecker::isValid(state, dist);
    }

    double detail::TimedValidityChecker::marginExcess(const ompl::base::State *state, double enough) const
    {
        const detail::PhaseClock::Timed timed(detail::CheckPhase::StateCheck);
        return ArmValidityChecker::marginExcess(state, enough);
    }

    detail::TimedMotionValidator::TimedMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                               ompl::base::MotionValidatorPtr inner)
        : ompl::base::MotionValidator(si)
        , inner_(std::move(inner))
    {
    }

    bool detail::TimedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const detail::PhaseClock::Timed timed(detail::CheckPhase::MotionCheck);
        return inner_->checkMotion(s1, s2);
    }

    bool detail::TimedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                           std::pair<ompl::base::State *, double> &lastValid) const
    {
        const detail::PhaseClock::Timed timed(detail::CheckPhase::MotionCheck);
        return inner_->checkMotion(s1, s2, lastValid);
    }

    void detail::TimedEndpointGoal::sampleGoal(ompl::base::State *state) const
    {
        const detail::PhaseClock::Timed timed(detail::CheckPhase::GoalSampling);
        EndpointGoal::sampleGoal(state);
    }

    unsigned int detail::TimedEndpointGoal::maxSampleCount() const
    {
        const detail::PhaseClock::Timed timed(detail::CheckPhase::GoalSampling);
        return EndpointGoal::maxSampleCount();
    }
} // namespace crplan
