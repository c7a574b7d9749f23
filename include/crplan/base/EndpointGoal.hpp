#pragma once
// The goal of a scene (docs/planners.md): section end-points with a tolerance on the sum over sections of
// end-point distances; sampleable through the closed-form IK.
#include "crplan/core/Kinematics.hpp"
#include "crplan/base/ShapeStateSpace.hpp"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include <mutex>
#include <optional>

namespace crplan
{
    /// Every goal sample is a goal state: within the space's bounds (planar: φ exactly ±π/2),
    /// inside the goal region and valid, because OMPL's planners use what they are given
    /// (docs/planners.md §8). When no goal state is found, maxSampleCount() is 0.
    class EndpointGoal : public ompl::base::GoalSampleableRegion
    {
    public:
        /// The space information's state space must be a ShapeStateSpace (else InputError); the
        /// goal end-points must solve by IK (else IkError).
        EndpointGoal(const ompl::base::SpaceInformationPtr &si, Points endpoints, double tolerance);

        const Points &endpoints() const { return endpoints_; }

        /// Σ_i ‖p_i(state) − g_i‖ (0 inside the goal end-points, so the threshold is the tolerance).
        double distanceGoal(const ompl::base::State *state) const override;

        /// A goal state near the goal end-points (random offsets of total length at most the
        /// tolerance, in the motion's plane) when one of kDrawsPerSample draws is one, else the
        /// reference goal state. Only to be called while maxSampleCount() > 0.
        void sampleGoal(ompl::base::State *state) const override;

        /// kGoalSamples (OMPL treats it as the size of the goal set) if there is a reference goal
        /// state, else 0. The reference is searched once, at the first call of this or sampleGoal()
        /// (the validity checker is set by then): the exact IK of the goal end-points if that is a
        /// goal state, else the first goal state among kReferenceDraws draws.
        unsigned int maxSampleCount() const override;

        static constexpr unsigned int kGoalSamples = 100;
        static constexpr int kDrawsPerSample = 64;
        static constexpr int kReferenceDraws = 1024;

    private:
        /// One random draw near the goal end-points into `state`; true if it is a goal state.
        bool drawGoalState(ompl::base::State *state) const;
        /// `shape` into `state` in the space's canonical form; true if it is a goal state.
        bool toGoalState(const Shape &shape, ompl::base::State *state) const;
        /// The reference goal state's shape, searched on the first call; empty if there is none.
        const std::optional<Shape> &reference() const;

        const ShapeStateSpace &space_;
        Points endpoints_;
        Shape exact_; ///< IK of the goal end-points
        mutable std::once_flag searched_;
        mutable std::optional<Shape> reference_;
        /// The goal's own generator, seeded from OMPL's seed when the goal is made, so that a seeded
        /// plan repeats in a process that planned before (a generator per thread would carry on).
        mutable ompl::RNG rng_;
        mutable std::mutex rngMutex_; ///< planners may sample the goal from several threads
    };
} // namespace crplan
