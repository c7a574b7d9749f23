#pragma once
// Parameters shared by the potential-field planners, declared on OMPL's ParamSet so they can be
// set by name (`--set alpha=0.9`) and recorded by benchmarks.
#include "crplan/base/ShapeStateSpace.hpp"
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/potential/PotentialField.hpp"

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>

#include <memory>
#include <string>

namespace crplan
{
    struct PotentialPlannerSettings
    {
        /// alpha, beta, lambda (default the thesis' reference vector (cos π/16, 0, sin π/16) of docs/planners.md),
        /// attractive, obstacle, k
        PotentialSettings potential{thesisReferenceWeights()};
        double step{1.0};                  ///< lattice δ (cm); the thesis does not state it
        std::string neighbourhood{"auto"}; ///< full | planar_yz | axis | auto
        bool thesisCompat{false};          ///< reproduce the thesis' own code (docs/planners.md)
        std::size_t maxIterations{1000};   ///< greedy: recorded configurations; best-first: expansions
        unsigned threads{0};               ///< candidate evaluation threads (0 = all cores)
    };

    /// Declares every field of `settings` on `planner`'s ParamSet, with OMPL's range suggestions.
    void declarePotentialParams(ompl::base::Planner &planner, PotentialPlannerSettings &settings);

    /// The lattice for the space's robot: "auto" picks `automatic`, except planar_yz for planar
    /// spaces.
    EndpointLattice latticeFor(const ShapeStateSpace &space, const PotentialPlannerSettings &settings,
                               Neighbourhood automatic);

    /// The obstacle term over the world's obstacles: capsule clearance (eq. 56/57), or the thesis'
    /// axis distance.
    std::unique_ptr<ObstaclePotential> obstacleTermFor(const CollisionWorld &world,
                                                       const PotentialPlannerSettings &settings);

    /// The problem's start as a lattice candidate (a state of `space`), and its goal as end-points
    /// and tolerance; throws InputError naming `user` when the problem is not an EndpointGoal problem
    /// with one start state.
    struct PotentialProblem
    {
        Candidate start;
        Points goal;
        double tolerance{0.0};
    };
    PotentialProblem potentialProblem(const ShapeStateSpace &space, const ompl::base::ProblemDefinition &pdef,
                                      const std::string &user);
} // namespace crplan
