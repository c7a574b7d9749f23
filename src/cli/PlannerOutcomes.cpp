#include "PlannerOutcomes.hpp"

#include <ompl/base/PlannerStatus.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace crplan::cli
{
    namespace
    {
        double median(std::vector<double> values)
        {
            std::sort(values.begin(), values.end());
            const std::size_t n = values.size();
            return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
        }
    } // namespace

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

    std::string outcomeSummary(const std::vector<PlannerOutcome> &outcomes)
    {
        std::ostringstream out;
        for (const PlannerOutcome &o : outcomes)
        {
            out << o.planner << ": " << o.solved << "/" << o.runs << " solved";
            if (o.crashed > 0)
                out << ", " << o.crashed << " crashed";
            if (!o.solveTimes.empty())
                out << ", median time " << median(o.solveTimes) << " s";
            out << "\n";
        }
        return out.str();
    }
} // namespace crplan::cli
