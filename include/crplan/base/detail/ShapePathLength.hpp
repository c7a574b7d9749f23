#pragma once
// Path length in the ShapeStateSpace's metric as an OMPL objective that informed planners
// (InformedRRTstar, BIT*, ABIT*) can use. Its cost-to-go heuristic is admissible (never above the
// length of any path to the goal region), which OMPL's informed planners prune by; see
// docs/planners.md §8. OMPL's direct informed sampler only supports Euclidean-like spaces, so
// informed sampling is rejection sampling here, with a bounded number of draws per sample.
#include "crplan/base/ShapeStateSpace.hpp"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace crplan::detail
{
    class ShapePathLength : public ompl::base::PathLengthOptimizationObjective
    {
    public:
        /// `si`'s state space must be a ShapeStateSpace; throws InputError otherwise. The cost-to-go
        /// heuristic is max(0, (EndpointGoal::distanceGoal − tolerance) / endpointSumLipschitz(space)),
        /// and 0 for other goals. OMPL's default, distanceGoal − tolerance, compares centimetres of
        /// end-point motion summed over sections with the metric, which moves them less: it
        /// overestimates.
        explicit ShapePathLength(const ompl::base::SpaceInformationPtr &si);

        /// The distance, less the margin of HeuristicMargin.hpp: admissible, never exact.
        ompl::base::Cost motionCostHeuristic(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                 unsigned int maxNumberCalls) const override;
    };

    /// L such that Σ_i ‖p_i(a) − p_i(b)‖ <= L·distance(a, b) for all states a, b within the space's
    /// bounds, p_i being section i's world end-point by forward kinematics. From bounds on how fast
    /// each end-point moves per unit of the metric's coordinates (s, w·b) of each section.
    double endpointSumLipschitz(const ShapeStateSpace &space);
} // namespace crplan::detail
