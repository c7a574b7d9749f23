#include "crplan/base/PathObjectives.hpp"
#include "crplan/core/ConfigurationDistances.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/base/detail/ShapePathLength.hpp"
#include "crplan/base/detail/ShapeStepObjective.hpp"

#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>

#include <sstream>

namespace crplan
{
    const char *toString(PathObjective objective)
    {
        switch (objective)
        {
        case PathObjective::PathLength:
            return "path_length";
        case PathObjective::WorkspaceLength:
            return "workspace_length";
        case PathObjective::ActuatorChange:
            return "actuator_change";
        case PathObjective::Clearance:
            return "clearance";
        }
        return "unknown";
    }

    const std::vector<PathObjective> &allPathObjectives()
    {
        static const std::vector<PathObjective> all = {PathObjective::PathLength, PathObjective::WorkspaceLength,
                                                       PathObjective::ActuatorChange, PathObjective::Clearance};
        return all;
    }

    PathObjective parsePathObjective(const std::string &name)
    {
        std::ostringstream known;
        for (PathObjective objective : allPathObjectives())
        {
            if (name == toString(objective))
                return objective;
            known << (known.tellp() > 0 ? ", " : "") << toString(objective);
        }
        throw InputError("unknown objective '" + name + "' (known: " + known.str() + ")");
    }

    ompl::base::OptimizationObjectivePtr makeObjective(PathObjective objective,
                                                       const ompl::base::SpaceInformationPtr &si)
    {
        switch (objective)
        {
        case PathObjective::PathLength:
            return std::make_shared<detail::ShapePathLength>(si);
        case PathObjective::WorkspaceLength:
            return std::make_shared<detail::ShapeStepObjective>(si, "Workspace path length (eta1)", workspaceStep);
        case PathObjective::ActuatorChange:
            return std::make_shared<detail::ShapeStepObjective>(si, "Actuator-length change (eta4)", actuatorStep);
        case PathObjective::Clearance:
            // The checker's clearance() is the body's exact clearance (ArmValidityChecker).
            return std::make_shared<ompl::base::MaximizeMinClearanceObjective>(si);
        }
        throw InputError("unknown objective");
    }
} // namespace crplan
