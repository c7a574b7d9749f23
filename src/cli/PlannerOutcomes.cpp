#include "PlannerOutcomes.hpp"

#include <cmath>
#include <string>

namespace crplan::cli
{
    std::vector<PlannerOutcome> plannerOutcomes(const ompl::tools::Benchmark::CompleteExperiment &experiment)
    {
        const std::string prefix = "geometric_";
        std::vector<PlannerOutcome> outcomes;
        for (const auto &planner : experiment.planners)
        {
            PlannerOutcome o;
            o.planner = planner.name.rfind(prefix, 0) == 0 ? planner.name.substr(prefix.size()) : planner.name;
            o.runs = planner.runs.size();
            for (int k = 1; k <= 6; ++k)
                o.measures.push_back({"eta" + std::to_string(k), {}});
            for (const auto &run : planner.runs)
            {
                if (run.at("solved BOOLEAN") != "1")
                    continue;
                ++o.solved;
                o.solveTimes.push_back(std::stod(run.at("time REAL")));
                for (auto &[name, values] : o.measures)
                    if (const auto it = run.find(name + " REAL"); it != run.end() && std::isfinite(std::stod(it->second)))
                        values.push_back(std::stod(it->second));
            }
            outcomes.push_back(std::move(o));
        }
        return outcomes;
    }
} // namespace crplan::cli
