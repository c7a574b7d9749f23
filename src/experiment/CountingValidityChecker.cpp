#include "crplan/experiment/detail/CountingValidityChecker.hpp"

namespace crplan
{
    detail::CountingValidityChecker::CountingValidityChecker(const ArmValidityChecker &counted)
        : ArmValidityChecker(counted)
    {
    }

    bool detail::CountingValidityChecker::isValid(const ompl::base::State *state) const
    {
        count_.fetch_add(1, std::memory_order_relaxed);
        return ArmValidityChecker::isValid(state);
    }

    bool detail::CountingValidityChecker::isValid(const ompl::base::State *state, double &dist) const
    {
        count_.fetch_add(1, std::memory_order_relaxed);
        return ArmValidityChecker::isValid(state, dist);
    }

    double detail::CountingValidityChecker::marginExcess(const ompl::base::State *state, double enough) const
    {
        count_.fetch_add(1, std::memory_order_relaxed);
        return ArmValidityChecker::marginExcess(state, enough);
    }

    detail::CheckCountingPlanner::CheckCountingPlanner(ompl::base::PlannerPtr inner,
                                               std::shared_ptr<detail::CountingValidityChecker> counter,
                                               const std::string &name)
        : ompl::base::Planner(inner->getSpaceInformation(), name)
        , inner_(std::move(inner))
        , counter_(std::move(counter))
    {
        specs_ = inner_->getSpecs();
        params_ = inner_->params(); // the parameters stay bound to the inner planner
    }

    ompl::base::PlannerStatus detail::CheckCountingPlanner::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        counter_->reset();
        const ompl::base::PlannerStatus status = inner_->solve(ptc);
        checks_ = counter_->count();
        return status;
    }

    void detail::CheckCountingPlanner::setProblemDefinition(const ompl::base::ProblemDefinitionPtr &pdef)
    {
        ompl::base::Planner::setProblemDefinition(pdef);
        inner_->setProblemDefinition(pdef);
    }

    void detail::CheckCountingPlanner::setup()
    {
        ompl::base::Planner::setup();
        inner_->setup();
    }

    void detail::CheckCountingPlanner::clear()
    {
        ompl::base::Planner::clear();
        inner_->clear();
        checks_ = 0;
    }

    void detail::CheckCountingPlanner::checkValidity() { inner_->checkValidity(); }

    void detail::CheckCountingPlanner::getPlannerData(ompl::base::PlannerData &data) const { inner_->getPlannerData(data); }
} // namespace crplan
