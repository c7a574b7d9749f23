#pragma once
// Every planner crplan offers, by name, behind OMPL's Planner interface: the potential planners
// and OMPL 1.5.2's geometric sampling planners.
#include "crplan/planners/PlannerParameters.hpp"

#include <ompl/base/Planner.h>

#include <map>
#include <string>
#include <vector>

namespace crplan
{
    /// Potential: crplan's lattice planners (PotentialPlanner), whose paths are lattice walks and
    /// are not shortcut. Sampling: OMPL's geometric sampling planners.
    enum class PlannerKind
    {
        Potential,
        Sampling
    };

    /// "potential" or "sampling".
    const char *toString(PlannerKind kind);

    struct PlannerEntry
    {
        std::string name;
        std::string description;
        PlannerKind kind{PlannerKind::Sampling};
    };

    /// All planner names with a one-line description, potential planners first.
    const std::vector<PlannerEntry> &plannerCatalogue();

    /// The catalogue entry of `name`; throws InputError for an unknown name (listing the known ones).
    const PlannerEntry &plannerEntry(const std::string &name);

    /// A new planner on `si` (its ompl::base::PlannerAllocator called); throws InputError for an
    /// unknown name (listing the known ones).
    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /// The parameters and defaults of the planner `name` (a fresh one on a one-section, obstacle-free
    /// problem); throws InputError for an unknown name. OMPL may warn while defaults are read.
    std::map<std::string, std::string> plannerDefaults(const std::string &name);

    /// What each parameter of the planner `name` accepts (parameterDomain on the same fresh planner);
    /// throws InputError for an unknown name.
    std::map<std::string, ParameterDomain> plannerDomains(const std::string &name);
} // namespace crplan
