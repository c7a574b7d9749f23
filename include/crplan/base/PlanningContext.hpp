#pragma once
// Everything a planner needs for one scene: the scene, its collision world, the ShapeStateSpace
// and an OMPL SpaceInformation with the arm's validity checker and motion validator.
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/ConservativeAdvancement.hpp"
#include "crplan/base/PathObjectives.hpp"
#include "crplan/scene/Scene.hpp"
#include "crplan/base/ShapeStateSpace.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <memory>

namespace crplan
{
    struct PlanningOptions
    {
        /// The body; by default with its distance fields' bounds, which spare the motion validator
        /// most clearance searches far from octomaps and meshes (BodyOptions::fieldBounds).
        BodyOptions body{withFieldBounds()};
        /// How the motion validator certifies motions (docs/motion-model.md §4).
        CertificationSettings certification;
        /// Whether the motion validator answers a motion asked about again from its last verdicts
        /// (the same answers; off only to measure what that saves, benchmarks/README.md).
        bool rememberMotions{true};

        static BodyOptions withFieldBounds()
        {
            BodyOptions options;
            options.fieldBounds = true;
            return options;
        }
    };

    class PlanningContext
    {
    public:
        explicit PlanningContext(Scene scene, PlanningOptions options = {});

        const Scene &scene() const { return scene_; }
        const CollisionWorld &world() const { return *world_; }
        const std::shared_ptr<ShapeStateSpace> &space() const { return space_; }
        const ompl::base::SpaceInformationPtr &spaceInformation() const { return si_; }
        const PlanningOptions &options() const { return options_; }

        /// A problem from the shape `start` to the end-points `goal` with the scene's tolerance
        /// (an EndpointGoal), optimising `objective`.
        ompl::base::ProblemDefinitionPtr problem(const Shape &start, const Points &goal,
                                                 PathObjective objective = PathObjective::PathLength) const;

    private:
        Scene scene_;
        PlanningOptions options_;
        std::shared_ptr<const CollisionWorld> world_;
        std::shared_ptr<ShapeStateSpace> space_;
        ompl::base::SpaceInformationPtr si_;
    };

    using PlanningContextPtr = std::shared_ptr<const PlanningContext>;
} // namespace crplan
