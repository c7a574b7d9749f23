// The --set name=value layer (setPlannerParameters): the first byte picks a registered planner, each
// following line "<byte><value>" sets the parameter the byte picks to the value. A value accepted
// must read back from the planner inside its domain (where the planner's default does: OMPL 1.5.2's
// PRMs declare max_nearest_neighbors without a getter, so it reads back as 0), and the planner must
// then set up on a small problem; a rejection must be an InputError.
#include "FuzzInput.hpp"

#include "crplan/base/PlanningContext.hpp"
#include "crplan/planners/PlannerRegistry.hpp"

#include <ompl/util/Console.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace
{
    /// One section between two straight shapes, no obstacle: parameters do not depend on the problem.
    struct Problem
    {
        crplan::Robot robot{"probe", {{28.0, 42.0, 3.0, 6.0, 4.5}}};
        crplan::Shape start{{35.0, 0.0, 0.0}};
        crplan::Shape goal{{38.0, 0.0, 0.0}};
        crplan::PlanningContext context{scene()};

        crplan::Scene scene() const
        {
            crplan::SceneConfiguration from, to;
            from.shape = start;
            from.xyz = crplan::forwardKinematics(robot, start);
            to.shape = goal;
            to.xyz = crplan::forwardKinematics(robot, goal);
            return crplan::Scene{"fuzz", robot, crplan::MotionMode::Spatial, {}, from, {}, to, 15.0};
        }
    };

    bool inDomain(const crplan::ParameterDomain &domain, const std::string &value)
    {
        using Kind = crplan::ParameterDomain::Kind;
        switch (domain.kind)
        {
        case Kind::Boolean:
            return value == "0" || value == "1";
        case Kind::Integer:
        case Kind::Real:
        {
            char *end = nullptr;
            const double number = std::strtod(value.c_str(), &end);
            const bool aboveLower = domain.lowerExcluded ? number > domain.lower : number >= domain.lower;
            return end != value.c_str() && *end == '\0' && aboveLower && number <= domain.upper;
        }
        case Kind::Choice:
            return std::find(domain.choices.begin(), domain.choices.end(), value) != domain.choices.end();
        case Kind::Text:
            return true;
        }
        return false;
    }

    /// Parameter name → value from the lines after the planner's byte (at most four parameters).
    std::map<std::string, std::string> valuesFrom(const std::string &lines, const ompl::base::Planner &planner)
    {
        std::vector<std::string> keys;
        for (const auto &[key, value] : crplan::plannerParameters(planner))
            keys.push_back(key);
        std::map<std::string, std::string> values;
        std::istringstream in(lines);
        std::string line;
        while (!keys.empty() && values.size() < 4 && std::getline(in, line))
            if (!line.empty())
                values[keys[static_cast<unsigned char>(line[0]) % keys.size()]] = line.substr(1);
        return values;
    }
} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const Problem problem;
    if (size == 0)
        return 0;
    const auto &catalogue = crplan::plannerCatalogue();
    const auto planner =
        crplan::makePlanner(catalogue[data[0] % catalogue.size()].name, problem.context.spaceInformation());
    const auto values = valuesFrom(crplan::fuzz::text(data + 1, size - 1), *planner);
    const auto defaults = crplan::plannerParameters(*planner);
    if (!crplan::fuzz::accepts([&] { crplan::setPlannerParameters(*planner, values); }))
        return 0;
    const auto now = crplan::plannerParameters(*planner);
    for (const auto &[key, value] : values)
    {
        const crplan::ParameterDomain domain = crplan::parameterDomain(*planner, key);
        if (inDomain(domain, defaults.at(key)) && !inDomain(domain, now.at(key)))
        {
            std::fprintf(stderr, "%s: %s = '%s' accepted, reads back as '%s', outside %s\n", planner->getName().c_str(),
                         key.c_str(), value.c_str(), now.at(key).c_str(), domain.describe().c_str());
            std::abort();
        }
    }
    planner->setProblemDefinition(
        problem.context.problem(problem.start, crplan::forwardKinematics(problem.robot, problem.goal)));
    planner->setup(); // an exception here is an accepted value the planner cannot run with
    return 0;
}
