#pragma once
// The optimisation objectives a planning problem can carry: path length in the ShapeStateSpace
// metric (the default), the path measures η1 (workspace path length, docs/path-measures.md eq. 63) and η4
// (actuator-length change, eq. 66) as additive motion costs, and the body's minimum clearance.
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>

#include <string>
#include <vector>

namespace crplan
{
    enum class PathObjective
    {
        PathLength,      ///< Σ ShapeStateSpace distance (ShapePathLength)
        WorkspaceLength, ///< η1: Σ ‖ΔQ^XYZ‖ over the path's motions (eq. 63)
        ActuatorChange,  ///< η4: Σ Σ_j |Δl_j| over the path's motions (eq. 66)
        Clearance        ///< maximise the least body clearance along the path (OMPL's own objective)
    };

    /// "path_length", "workspace_length", "actuator_change", "clearance".
    const char *toString(PathObjective objective);
    const std::vector<PathObjective> &allPathObjectives();
    /// Throws InputError naming `name` and the known names.
    PathObjective parsePathObjective(const std::string &name);

    /// The objective on `si`, whose state space must be a ShapeStateSpace.
    ompl::base::OptimizationObjectivePtr makeObjective(PathObjective objective,
                                                       const ompl::base::SpaceInformationPtr &si);
} // namespace crplan
