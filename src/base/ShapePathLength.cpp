#include "crplan/base/detail/ShapePathLength.hpp"

#include "crplan/base/EndpointGoal.hpp"
#include "crplan/base/detail/BoundedRejectionSampler.hpp"
#include "crplan/base/detail/HeuristicMargin.hpp"

#include <algorithm>
#include <cmath>

namespace crplan
{
    detail::ShapePathLength::ShapePathLength(const ompl::base::SpaceInformationPtr &si)
        : ompl::base::PathLengthOptimizationObjective(si)
    {
        const double lipschitz =
            detail::endpointSumLipschitz(requireShapeStateSpace(*si->getStateSpace(), "path length objective"));
        setCostToGoHeuristic([lipschitz](const ompl::base::State *state, const ompl::base::Goal *goal)
                             {
                                 const auto *endpoints = dynamic_cast<const EndpointGoal *>(goal);
                                 if (endpoints == nullptr)
                                     return ompl::base::Cost(0.0);
                                 const double beyond = endpoints->distanceGoal(state) - endpoints->getThreshold();
                                 return ompl::base::Cost(std::max(0.0, beyond) / lipschitz);
                             });
    }

    ompl::base::Cost detail::ShapePathLength::motionCostHeuristic(const ompl::base::State *s1,
                                                          const ompl::base::State *s2) const
    {
        return ompl::base::Cost(detail::strictlyBelow(motionCost(s1, s2).value()));
    }

    ompl::base::InformedSamplerPtr
    detail::ShapePathLength::allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                               unsigned int maxNumberCalls) const
    {
        return detail::allocBoundedRejectionSampler(probDefn, maxNumberCalls);
    }

    double detail::endpointSumLipschitz(const ShapeStateSpace &space)
    {
        // Moving section j alone at metric speed 1 (ṡ² + ‖w·ḃ‖² = 1, b the bending vector): its arc end
        // e_j = ∫_0^s R(σ·(−b_y, b_x, 0))·z dσ moves at most |ṡ| + (s²/2)·‖ḃ‖ (the rotation vector
        // σ·(−b_y, b_x, 0) changes by σ‖ḃ‖ and exp is 1-Lipschitz), and its end frame turns at most
        // at |ṡ|·‖b‖ + s·‖ḃ‖ rad, carrying every later end-point p_i at lever ‖p_i − e_j‖ <= the dead
        // and arc lengths between them. Σ_i ‖ṗ_i‖ <= A_j|ṡ| + B_j‖w·ḃ‖, and Cauchy–Schwarz over the
        // sections gives L = sqrt(Σ_j A_j² + B_j²) along the straight line in (s, w·b), whose
        // length is the distance (the bounds are convex in these coordinates).
        const Robot &robot = space.robot();
        const std::size_t n = robot.size();
        double squared = 0.0;
        for (std::size_t j = 0; j < n; ++j)
        {
            const SectionParams &p = robot.section(j);
            const double pointsMoved = double(n - j); // p_j … p_{n−1}
            double leverSum = 0.0, lever = 0.0;
            for (std::size_t i = j + 1; i < n; ++i)
            {
                lever += robot.section(i - 1).deadLength + robot.section(i).lMax;
                leverSum += lever;
            }
            const double a = pointsMoved + leverSum * space.limits(j).kappaBound();
            const double b = (pointsMoved * 0.5 * p.lMax * p.lMax + leverSum * p.lMax) / space.bendingWeight(j);
            squared += a * a + b * b;
        }
        return std::sqrt(squared);
    }
} // namespace crplan
