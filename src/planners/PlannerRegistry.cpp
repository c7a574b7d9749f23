#include "crplan/planners/PlannerRegistry.hpp"

#include "crplan/base/PlanningContext.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/planners/BestFirstPotential.hpp"
#include "crplan/planners/GreedyPotential.hpp"

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <functional>
#include <type_traits>
#include <sstream>

namespace crplan
{
    namespace
    {
        struct Registered
        {
            PlannerEntry entry;
            ompl::base::PlannerAllocator make;
        };

        /// Every planner here, crplan's potential planners as OMPL's own, is made from the space
        /// information alone (docs/planners.md §5).
        template <typename P> Registered planner(const char *name, const char *description)
        {
            constexpr PlannerKind kind =
                std::is_base_of_v<PotentialPlanner, P> ? PlannerKind::Potential : PlannerKind::Sampling;
            return {{name, description, kind},
                    [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<P>(si); }};
        }

        const std::vector<Registered> &registry()
        {
            namespace og = ompl::geometric;
            static const std::vector<Registered> planners = {
                planner<GreedyPotential>("greedy_potential", "the thesis' greedy potential-field walk (docs/planners.md)"),
                planner<BestFirstPotential>("best_first_potential", "best-first search over the same lattice"),
                planner<og::RRT>("RRT", "rapidly-exploring random tree"),
                planner<og::RRTConnect>("RRTConnect", "bidirectional RRT"),
                planner<og::RRTstar>("RRTstar", "asymptotically optimal RRT"),
                planner<og::InformedRRTstar>("InformedRRTstar", "RRT* with informed sampling"),
                planner<og::RRTXstatic>("RRTXstatic", "RRTX for static environments"),
                planner<og::LazyRRT>("LazyRRT", "RRT with lazy collision checking"),
                planner<og::BiTRRT>("BiTRRT", "bidirectional transition-based RRT"),
                planner<og::TRRT>("TRRT", "transition-based RRT"),
                planner<og::PRM>("PRM", "probabilistic roadmap"),
                planner<og::PRMstar>("PRMstar", "asymptotically optimal PRM"),
                planner<og::LazyPRM>("LazyPRM", "PRM with lazy collision checking"),
                planner<og::LazyPRMstar>("LazyPRMstar", "asymptotically optimal lazy PRM"),
                planner<og::KPIECE1>("KPIECE1", "interior/exterior cell exploration (uses the projection)"),
                planner<og::BKPIECE1>("BKPIECE1", "bidirectional KPIECE"),
                planner<og::LBKPIECE1>("LBKPIECE1", "lazy bidirectional KPIECE"),
                planner<og::EST>("EST", "expansive space trees"),
                planner<og::BiEST>("BiEST", "bidirectional EST"),
                planner<og::ProjEST>("ProjEST", "projection-based EST"),
                planner<og::SBL>("SBL", "single-query bidirectional lazy planner (uses the projection)"),
                planner<og::STRIDE>("STRIDE", "EST guided by a geometric near-neighbour tree"),
                planner<og::PDST>("PDST", "path-directed subdivision trees"),
                planner<og::FMT>("FMT", "fast marching tree"),
                planner<og::BFMT>("BFMT", "bidirectional fast marching tree"),
                planner<og::SST>("SST", "stable sparse RRT"),
                planner<og::BITstar>("BITstar", "batch informed trees"),
                planner<og::ABITstar>("ABITstar", "advanced BIT*"),
            };
            return planners;
        }

        std::string knownNames()
        {
            std::ostringstream out;
            for (const auto &r : registry())
                out << (out.tellp() > 0 ? ", " : "") << r.entry.name;
            return out.str();
        }
    } // namespace

    const std::vector<PlannerEntry> &plannerCatalogue()
    {
        static const std::vector<PlannerEntry> catalogue = []
        {
            std::vector<PlannerEntry> out;
            for (const auto &r : registry())
                out.push_back(r.entry);
            return out;
        }();
        return catalogue;
    }

    const char *toString(PlannerKind kind)
    {
        return kind == PlannerKind::Potential ? "potential" : "sampling";
    }

    namespace
    {
        const Registered &registered(const std::string &name)
        {
            for (const auto &r : registry())
                if (r.entry.name == name)
                    return r;
            throw InputError("unknown planner '" + name + "' (known: " + knownNames() + ")");
        }
    } // namespace

    const PlannerEntry &plannerEntry(const std::string &name)
    {
        return registered(name).entry;
    }

    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
    {
        return registered(name).make(si);
    }

    namespace
    {
        /// Parameters do not depend on the problem, so a fresh planner on the smallest one will do.
        template <typename Read> auto readFreshPlanner(const std::string &name, Read read)
        {
            const Robot robot("probe", {{28.0, 42.0, 3.0, 6.0, 4.5}});
            SceneConfiguration straight;
            straight.shape = {{35.0, 0.0, 0.0}};
            straight.xyz = forwardKinematics(robot, straight.shape);
            const Scene probe{"probe", robot, MotionMode::Spatial, {}, straight, {}, straight, 15.0};
            const PlanningContext context(probe);
            return read(*makePlanner(name, context.spaceInformation()));
        }
    } // namespace

    std::map<std::string, std::string> plannerDefaults(const std::string &name)
    {
        return readFreshPlanner(name, plannerParameters);
    }

    std::map<std::string, ParameterDomain> plannerDomains(const std::string &name)
    {
        return readFreshPlanner(name,
                                [](const ompl::base::Planner &planner)
                                {
                                    std::map<std::string, ParameterDomain> domains;
                                    for (const auto &[key, value] : plannerParameters(planner))
                                        domains[key] = parameterDomain(planner, key);
                                    return domains;
                                });
    }
} // namespace crplan
