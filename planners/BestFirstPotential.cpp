#include "crplan/planners/BestFirstPotential.hpp"

#include "crplan/planners/GreedyWalk.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <queue>

namespace crplan
{
    namespace
    {
        struct Node
        {
            Candidate config;
            std::vector<Eigen::Vector3i> k;
            long parent{-1};
        };

        using LatticeKey = std::vector<int>;

        LatticeKey keyOf(const std::vector<Eigen::Vector3i> &k)
        {
            LatticeKey key;
            for (const auto &v : k)
                key.insert(key.end(), {v.x(), v.y(), v.z()});
            return key;
        }

        /// eq. 58-60's affine rescaling of one term, frozen: U ↦ (U − min)/(max − min).
        struct Rescale
        {
            double min{0.0}, range{1.0};
            double operator()(double u) const { return (u - min) / range; }
        };

        Rescale rescaleOf(const std::vector<Candidate> &candidates, double Candidate::*term)
        {
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const Candidate &c : candidates)
                if (c.valid)
                {
                    lo = std::min(lo, c.*term);
                    hi = std::max(hi, c.*term);
                }
            if (!(hi > lo))
                return {std::isfinite(lo) ? lo : 0.0, 1.0};
            return {lo, hi - lo};
        }
    } // namespace

    BestFirstPotential::BestFirstPotential(const ompl::base::SpaceInformationPtr &si, PlanningContextPtr context)
        : PotentialPlanner(si, "best_first_potential", std::move(context),
                           []
                           {
                               PotentialPlannerSettings defaults;
                               defaults.neighbourhood = "axis";
                               defaults.maxIterations = 200000;
                               return defaults;
                           }())
    {
        addPlannerProgressProperty("expansions INTEGER", [this] { return std::to_string(expansions_); });
        addPlannerProgressProperty("evaluations INTEGER", [this] { return std::to_string(evaluations_); });
    }

    void BestFirstPotential::clear()
    {
        PotentialPlanner::clear();
        expansions_ = evaluations_ = 0;
    }

    ompl::base::PlannerStatus BestFirstPotential::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        expansions_ = evaluations_ = 0;
        const PotentialProblem problem = potentialProblem(*context_, *pdef_);
        const auto obstacle = obstacleTermFor(*context_, settings_);
        const PotentialField field(context_->scene().robot, problem.goal, *obstacle, settings_.potential,
                                   context_->options().body.samplesPerSection);
        const EndpointLattice lattice = latticeFor(*context_, settings_, Neighbourhood::Axis);
        const std::size_t n = problem.goal.size();
        const Points &origin = problem.start.xyz;

        std::vector<Node> nodes;
        nodes.push_back({problem.start, std::vector<Eigen::Vector3i>(n, Eigen::Vector3i::Zero()), -1});
        field.evaluate(problem.start.shape.data(), nodes[0].config);

        // Freeze eq. 58-60's rescaling on the start's neighbourhood.
        std::vector<Candidate> neighbourhood;
        evaluateNeighbourhood(field, lattice, origin, nodes[0].k, problem.start.shape, settings_.threads,
                              neighbourhood);
        const Rescale attractive = rescaleOf(neighbourhood, &Candidate::attractive);
        const Rescale limit = rescaleOf(neighbourhood, &Candidate::limit);
        const Rescale obstacleTerm = rescaleOf(neighbourhood, &Candidate::obstacle);
        const auto &w = settings_.potential.weights;
        const auto priority = [&](const Candidate &c)
        { return w.alpha * attractive(c.attractive) + w.beta * limit(c.limit) + w.lambda * obstacleTerm(c.obstacle); };

        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        std::map<LatticeKey, std::size_t> visited{{keyOf(nodes[0].k), 0}};
        open.push({priority(nodes[0].config), 0});
        std::size_t best = 0, reached = std::numeric_limits<std::size_t>::max();
        double bestDistance = field.goalDistance(nodes[0].config.xyz);
        Candidate candidate;
        candidate.xyz.resize(n);
        const MotionCheck motionValid = motionCheck();
        while (!open.empty() && !ptc && expansions_ < settings_.maxIterations)
        {
            const std::size_t current = open.top().second;
            open.pop();
            if (field.goalDistance(nodes[current].config.xyz) <= problem.tolerance)
            {
                reached = current;
                break;
            }
            ++expansions_;
            for (std::size_t c = 0; c < lattice.size(); ++c)
            {
                if (c == lattice.currentIndex())
                    continue;
                std::vector<Eigen::Vector3i> k = nodes[current].k;
                for (std::size_t i = 0; i < n; ++i)
                    k[i] += lattice.offset(c, i);
                LatticeKey key = keyOf(k);
                if (!visited.emplace(key, nodes.size()).second)
                    continue;
                for (std::size_t i = 0; i < n; ++i)
                    candidate.xyz[i] = lattice.point(origin[i], k[i]);
                field.evaluate(nodes[current].config.shape.data(), candidate);
                ++evaluations_;
                if (!candidate.valid)
                    continue;
                if (motionValid && !motionValid(nodes[current].config, candidate))
                {
                    visited.erase(key); // it may still be reached from elsewhere
                    continue;
                }
                nodes.push_back({candidate, std::move(k), long(current)});
                const double distance = field.goalDistance(candidate.xyz);
                if (distance < bestDistance)
                {
                    bestDistance = distance;
                    best = nodes.size() - 1;
                }
                open.push({priority(candidate), nodes.size() - 1});
            }
        }

        const bool exact = reached != std::numeric_limits<std::size_t>::max();
        const std::size_t last = exact ? reached : best;
        std::vector<std::size_t> chain;
        for (long i = long(last); i >= 0; i = nodes[std::size_t(i)].parent)
            chain.push_back(std::size_t(i));
        std::reverse(chain.begin(), chain.end());

        std::vector<const Candidate *> configurations;
        for (std::size_t j = 1; j < chain.size(); ++j)
            configurations.push_back(&nodes[chain[j]].config);
        OMPL_INFORM("%s: %zu expansions, %zu evaluations, %s", getName().c_str(), expansions_, evaluations_,
                    exact ? "goal reached" : "goal not reached");
        return report(configurations, field, problem);
    }
} // namespace crplan
