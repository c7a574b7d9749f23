#include "crplan/planners/BestFirstPotential.hpp"
#include "crplan/core/ConfigurationDistances.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/potential/LatticeKey.hpp"

#include <cmath>
#include <functional>
#include <queue>
#include <tuple>
#include <unordered_set>

namespace crplan
{
    namespace
    {
        using LatticePoint = std::vector<Eigen::Vector3i>;

        /// Every move of the lattice but the null one; planar scenes keep only the moves within the
        /// base YZ plane (docs/planners.md: the planar experiments move y and z only).
        std::vector<LatticePoint> movesOf(const EndpointLattice &lattice, std::size_t sections, bool planar)
        {
            std::vector<LatticePoint> moves;
            for (std::size_t c = 0; c < lattice.size(); ++c)
            {
                if (c == lattice.currentIndex())
                    continue;
                LatticePoint move(sections);
                bool inPlane = true;
                for (std::size_t i = 0; i < sections; ++i)
                {
                    move[i] = lattice.offset(c, i);
                    inPlane = inPlane && move[i].x() == 0;
                }
                if (inPlane || !planar)
                    moves.push_back(std::move(move));
            }
            return moves;
        }

        struct Node
        {
            LatticePoint k;
            Candidate config;
            std::size_t parent;
            double length; ///< g: Σ over the moves from the start of Σ_i ‖Δp_i‖ (cm)
            enum class MoveState
            {
                Unchecked,
                Valid,
                Invalid
            } move; ///< of the move from the parent
        };

        struct OpenEntry
        {
            double priority, potential;
            std::size_t node;
            bool operator>(const OpenEntry &o) const
            {
                return std::tie(priority, potential, node) > std::tie(o.priority, o.potential, o.node);
            }
        };

        struct SearchOptions
        {
            PotentialWeights weights;
            double heuristicWeight;
            std::size_t maxExpansions;
            MotionCheck motionValid; ///< empty: configurations only (thesis_compat)
            bool planar;
            double goalReach; ///< Σ end-point distance (cm) within which the goal itself is tried
        };

        class LatticeSearch
        {
        public:
            LatticeSearch(const PotentialField &field, const EndpointLattice &lattice, const PotentialProblem &problem,
                          SearchOptions options)
                : field_(field)
                , lattice_(lattice)
                , problem_(problem)
                , options_(std::move(options))
                , moves_(movesOf(lattice, problem.goal.size(), options_.planar))
            {
                Node start{LatticePoint(problem.goal.size(), Eigen::Vector3i::Zero()), problem.start, 0, 0.0,
                           Node::MoveState::Valid};
                field_.evaluate(problem.start.shape.data(), start.config);
                visited_.emplace(start.k);
                bestDistance_ = field_.goalDistance(start.config.xyz);
                reached_ = bestDistance_ <= problem_.tolerance;
                push(std::move(start));
            }

            void run(const ompl::base::PlannerTerminationCondition &ptc)
            {
                while (!reached_ && !open_.empty() && expansions_ < options_.maxExpansions && !ptc)
                {
                    const std::size_t current = open_.top().node;
                    open_.pop();
                    if (admit(current) && !reached_)
                        expand(current);
                }
            }

            bool reached() const { return reached_; }
            /// The stop rule that ended run() (docs/planners.md §4).
            const char *stop() const
            {
                if (reached_)
                    return "goal reached";
                if (open_.empty())
                    return "queue empty";
                return expansions_ >= options_.maxExpansions ? "expansion cap" : "terminated";
            }
            std::size_t expansions() const { return expansions_; }
            std::size_t evaluations() const { return evaluations_; }

            /// The configurations after the start up to the goal, or else up to the accepted
            /// configuration nearest to it.
            std::vector<const Candidate *> path() const
            {
                std::vector<const Candidate *> configurations;
                for (std::size_t i = best_; i != 0; i = nodes_[i].parent)
                    configurations.push_back(&nodes_[i].config);
                return {configurations.rbegin(), configurations.rend()};
            }

        private:
            /// eq. 48 in raw units.
            double potential(const Candidate &c) const
            {
                const PotentialWeights &w = options_.weights;
                return w.alpha * c.attractive + (w.beta > 0.0 ? w.beta * c.limit : 0.0) +
                       (w.lambda > 0.0 ? w.lambda * c.obstacle : 0.0);
            }

            void push(Node node)
            {
                const double u = potential(node.config);
                open_.push({node.length + options_.heuristicWeight * u, u, nodes_.size()});
                nodes_.push_back(std::move(node));
            }

            /// Checks the move from the parent, once (lazily: most generated configurations are never
            /// expanded), then records the configuration as the nearest to the goal or the goal
            /// itself. A configuration reached by an invalid move leaves the visited set, as another
            /// parent may still reach it validly.
            bool admit(std::size_t index)
            {
                Node &node = nodes_[index];
                if (node.move == Node::MoveState::Unchecked)
                {
                    const bool valid =
                        !options_.motionValid || options_.motionValid(nodes_[node.parent].config, node.config);
                    node.move = valid ? Node::MoveState::Valid : Node::MoveState::Invalid;
                    if (!valid)
                        visited_.erase(LatticeKey(node.k));
                }
                if (node.move == Node::MoveState::Invalid)
                    return false;
                const double distance = field_.goalDistance(node.config.xyz);
                if (distance < bestDistance_)
                {
                    bestDistance_ = distance;
                    best_ = index;
                }
                reached_ = distance <= problem_.tolerance;
                return true;
            }

            /// Tries the move from `current` straight to the goal's end-points, when they are within
            /// reach: the lattice is anchored at the start, so near the goal its points may all miss
            /// a tolerance smaller than a cell (docs/planners.md §4). True when that reached the goal.
            bool connectGoal(std::size_t current)
            {
                const Candidate &from = nodes_[current].config;
                if (field_.goalDistance(from.xyz) > options_.goalReach)
                    return false;
                Node goal{nodes_[current].k, {}, current, 0.0, Node::MoveState::Valid};
                goal.config.xyz = problem_.goal;
                field_.evaluate(from.shape.data(), goal.config);
                ++evaluations_;
                if (!goal.config.valid || (options_.motionValid && !options_.motionValid(from, goal.config)))
                    return false;
                goal.length = nodes_[current].length +
                              endpointDistanceSum(from.xyz.data(), goal.config.xyz.data(), problem_.goal.size());
                push(std::move(goal));
                return admit(nodes_.size() - 1) && reached_;
            }

            void expand(std::size_t current)
            {
                ++expansions_;
                if (connectGoal(current))
                    return;
                const std::size_t n = problem_.goal.size();
                for (const LatticePoint &move : moves_)
                {
                    Node next{nodes_[current].k, {}, current, 0.0, Node::MoveState::Unchecked};
                    for (std::size_t i = 0; i < n; ++i)
                        next.k[i] += move[i];
                    if (!visited_.emplace(next.k).second)
                        continue;
                    next.config.xyz.resize(n);
                    for (std::size_t i = 0; i < n; ++i)
                        next.config.xyz[i] = lattice_.point(problem_.start.xyz[i], next.k[i]);
                    field_.evaluate(nodes_[current].config.shape.data(), next.config);
                    ++evaluations_;
                    if (!next.config.valid)
                        continue;
                    const Candidate &from = nodes_[current].config;
                    next.length =
                        nodes_[current].length + endpointDistanceSum(from.xyz.data(), next.config.xyz.data(), n);
                    const bool goal = field_.goalDistance(next.config.xyz) <= problem_.tolerance;
                    push(std::move(next));
                    // A goal configuration ends the search as soon as its move is valid.
                    if (goal && admit(nodes_.size() - 1) && reached_)
                        return;
                }
            }

            const PotentialField &field_;
            const EndpointLattice &lattice_;
            const PotentialProblem &problem_;
            SearchOptions options_;
            std::vector<LatticePoint> moves_;
            std::vector<Node> nodes_;
            std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open_;
            std::unordered_set<LatticeKey, LatticeKey::Hash> visited_;
            std::size_t best_{0}, expansions_{0}, evaluations_{0};
            double bestDistance_{0.0};
            bool reached_{false};
        };
    } // namespace

    BestFirstPotential::BestFirstPotential(const ompl::base::SpaceInformationPtr &si)
        : PotentialPlanner(si, "best_first_potential",
                           []
                           {
                               PotentialPlannerSettings defaults;
                               defaults.step = 6.0;
                               defaults.potential.attractive = AttractiveVariant::Eq50;
                               defaults.maxIterations = 200000;
                               return defaults;
                           }())
    {
        params().declareParam<double>(
            "heuristic_weight",
            [this](double w)
            {
                if (!(w > 0.0) || !std::isfinite(w))
                    throw InputError("heuristic_weight must be a finite number > 0");
                heuristicWeight_ = w;
            },
            [this] { return heuristicWeight_; });
        params()["heuristic_weight"].setRangeSuggestion("1.:1.:64."); // w of docs/planners.md §4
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
        const PotentialProblem problem = potentialProblem(space_, *pdef_, getName());
        const CollisionWorld &obstacles = world();
        const auto obstacle = obstacleTermFor(obstacles, settings_);
        const PotentialField field(space_.robot(), problem.goal, *obstacle, settings_.potential,
                                   obstacles.options().samplesPerSection);
        const bool planar = space_.motionMode() == MotionMode::PlanarYZ;
        // auto: 9^n in-plane moves for planar scenes, 6n axis moves for spatial ones (27^n would
        // cost ~60 ms per expansion).
        const EndpointLattice lattice =
            latticeFor(space_, settings_, planar ? Neighbourhood::PlanarYZ : Neighbourhood::Axis);
        LatticeSearch search(field, lattice, problem,
                             {settings_.potential.weights, heuristicWeight_, settings_.maxIterations, motionCheck(),
                              planar, problem.tolerance + 2.0 * settings_.step * double(problem.goal.size())});
        search.run(ptc);
        expansions_ = search.expansions();
        evaluations_ = search.evaluations();
        stopReason_ = search.stop();
        OMPL_INFORM("%s: %zu expansions, %zu evaluations, stopped by %s", getName().c_str(), expansions_, evaluations_,
                    stopReason_.c_str());
        return report(search.path(), field, problem);
    }
} // namespace crplan
