#pragma once
// Every planner crplan offers, by name, behind OMPL's Planner interface: the potential planners
// and OMPL 1.5.2's geometric sampling planners.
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

    /// Sets parameters by name; throws InputError naming an unknown parameter (with the planner's
    /// known ones) or a value the parameter rejects.
    void setPlannerParameters(ompl::base::Planner &planner, const std::map<std::string, std::string> &values);

    /// Parameter name → current value (the defaults on a fresh planner).
    std::map<std::string, std::string> plannerParameters(const ompl::base::Planner &planner);

    /// The parameters and defaults of the planner `name` (a fresh one on a one-section, obstacle-free
    /// problem); throws InputError for an unknown name. OMPL may warn while defaults are read.
    std::map<std::string, std::string> plannerDefaults(const std::string &name);
} // namespace crplan
