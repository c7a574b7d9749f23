#include "crplan/results/PlannerOutcomes.hpp"

#include <ompl/base/PlannerStatus.h>

#include <algorithm>
#include <functional>
#include <iomanip>
#include <map>
#include <set>
#include <cmath>
#include <sstream>
#include <string>

namespace crplan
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

    namespace
    {
        using RunProperties = ompl::tools::Benchmark::RunProperties;

        /// The outcomes of the runs `counts` admits.
        std::vector<PlannerOutcome> outcomesOf(const ompl::tools::Benchmark::CompleteExperiment &experiment,
                                               const std::function<bool(const RunProperties &)> &counts)
        {
            const std::string prefix = "geometric_";
            const std::string crash = std::to_string(int(ompl::base::PlannerStatus::CRASH));
            std::vector<PlannerOutcome> outcomes;
            for (const auto &planner : experiment.planners)
            {
                PlannerOutcome o;
                o.planner = planner.name.rfind(prefix, 0) == 0 ? planner.name.substr(prefix.size()) : planner.name;
                for (int k = 1; k <= 6; ++k)
                    o.measures.push_back({"eta" + std::to_string(k), {}});
                for (const auto &run : planner.runs)
                {
                    if (!counts(run))
                        continue;
                    ++o.runs;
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

        std::string propertyOf(const RunProperties &run, const std::string &name)
        {
            const auto it = run.find(name);
            return it == run.end() ? std::string() : it->second;
        }

        std::string medianText(const std::vector<double> &values, int digits)
        {
            if (values.empty())
                return "–";
            std::ostringstream text;
            text << std::fixed << std::setprecision(digits) << median(values);
            return text.str();
        }
    } // namespace

    std::vector<PlannerOutcome> plannerOutcomes(const ompl::tools::Benchmark::CompleteExperiment &experiment)
    {
        return outcomesOf(experiment, [](const RunProperties &) { return true; });
    }

    std::vector<FamilyOutcome> familyOutcomes(const ompl::tools::Benchmark::CompleteExperiment &experiment)
    {
        std::vector<std::string> order;
        std::map<std::string, std::set<std::string>> problems;
        for (const auto &planner : experiment.planners)
            for (const RunProperties &run : planner.runs)
            {
                const std::string family = propertyOf(run, "family TEXT");
                if (family.empty())
                    continue;
                if (problems.count(family) == 0)
                    order.push_back(family);
                problems[family].insert(propertyOf(run, "problem TEXT"));
            }
        std::vector<FamilyOutcome> families;
        for (const std::string &family : order)
            families.push_back({family, problems[family].size(),
                                outcomesOf(experiment, [&](const RunProperties &run)
                                           { return propertyOf(run, "family TEXT") == family; })});
        return families;
    }

    std::string familySummary(const std::vector<FamilyOutcome> &families, const std::string &title)
    {
        std::ostringstream out;
        out << "# " << title << ": results per family\n\n"
            << "Solved: an exact path within the time limit (crashed runs never count). Times and path measures\n"
            << "(η1 workspace length, η4 actuator change, cm; docs/path-measures.md) are medians over the solved runs.\n";
        for (const FamilyOutcome &f : families)
        {
            out << "\n## " << f.family << " (" << f.problems << " problems)\n\n"
                << "| planner | solved | success | median time (s) | median η1 | median η4 |\n"
                << "|---|---|---|---|---|---|\n";
            for (const PlannerOutcome &o : f.planners)
            {
                const auto measure = [&](const std::string &name)
                {
                    for (const auto &[key, values] : o.measures)
                        if (key == name)
                            return medianText(values, 1);
                    return std::string("–");
                };
                out << "| " << o.planner << " | " << o.solved << "/" << o.runs << " | "
                    << (o.runs == 0 ? std::string("–") : std::to_string(int(std::lround(100.0 * o.solved / o.runs))) + " %")
                    << " | " << medianText(o.solveTimes, 3) << " | " << measure("eta1") << " | " << measure("eta4")
                    << " |\n";
            }
        }
        return out.str();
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
} // namespace crplan
