#pragma once
// The goal of a scene (docs/planners.md): section end-points with a tolerance on the sum over sections of
// end-point distances; sampleable through the closed-form IK.
#include "crplan/core/Kinematics.hpp"
#include "crplan/base/ShapeStateSpace.hpp"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include <mutex>

namespace crplan
{
    class EndpointGoal : public ompl::base::GoalSampleableRegion
    {
    public:
        /// The space information's state space must be a ShapeStateSpace (else InputError).
        EndpointGoal(const ompl::base::SpaceInformationPtr &si, Points endpoints, double tolerance);

        const Points &endpoints() const { return endpoints_; }

        /// Σ_i ‖p_i(state) − g_i‖ (0 inside the goal end-points, so the threshold is the tolerance).
        double distanceGoal(const ompl::base::State *state) const override;

        /// A state whose end-points lie within the tolerance of the goal's (random offsets of total
        /// length at most the tolerance, in the motion's plane), within the Jones limits and valid
        /// when such a state is found within a bounded number of attempts; else the exact goal.
        void sampleGoal(ompl::base::State *state) const override;
        unsigned int maxSampleCount() const override;

        /// How many goal states a planner may draw (OMPL treats it as the size of the goal set).
        static constexpr unsigned int kGoalSamples = 100;

    private:
        const ShapeStateSpace &space_;
        Points endpoints_;
        Shape exact_; ///< IK of the goal end-points
        /// The goal's own generator, seeded from OMPL's seed when the goal is made, so that a seeded
        /// plan repeats in a process that planned before (a generator per thread would carry on).
        mutable ompl::RNG rng_;
        mutable std::mutex rngMutex_; ///< planners may sample the goal from several threads
    };
} // namespace crplan
