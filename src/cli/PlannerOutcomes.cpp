#include "PlannerOutcomes.hpp"

#include <ompl/base/PlannerStatus.h>

#include <cmath>
#include <string>

namespace crplan::cli
{
    std::vector<PlannerOutcome> plannerOutcomes(const ompl::tools::Benchmark::CompleteExperiment &experiment)
    {
        const std::string prefix = "geometric_";
        const std::string crash = std::to_string(int(ompl::base::PlannerStatus::CRASH));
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
                // A crashed run's path, if any, came after its planner was cancelled: not a solve.
                if (const auto status = run.find("status ENUM"); status != run.end() && status->second == crash)
                {
                    ++o.crashed;
                    continue;
                }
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
