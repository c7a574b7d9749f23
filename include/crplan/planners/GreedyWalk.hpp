#pragma once
// The thesis' greedy potential-field walk on the end-point lattice (docs/planners.md), independent of OMPL
// so it can be tested against hand computations; the GreedyPotential planner wraps it.
#include "crplan/potential/PotentialField.hpp"
#include "crplan/planners/WorkerTeam.hpp"

#include <functional>

namespace crplan
{
    enum class GreedyStop
    {
        NoMove,       ///< the chosen candidate is the current configuration
        Repeat,       ///< the chosen candidate was already recorded in this leg
        IterationCap, ///< max_iterations configurations recorded
        Terminated,   ///< the caller's termination condition fired
        Stuck         ///< no valid candidate at all (the current configuration is invalid)
    };

    const char *toString(GreedyStop stop);

    /// Whether the motion between two valid configurations is valid too.
    using MotionCheck = std::function<bool(const Candidate &from, const Candidate &to)>;

    /// How a neighbourhood is evaluated; both give the same candidates.
    enum class NeighbourhoodEvaluation
    {
        PrefixTree,  ///< shared section prefixes (PrefixTreeEvaluator.hpp); per candidate for the axis lattice
        PerCandidate ///< PotentialField::evaluate on every candidate: the straightforward reference
    };

    struct GreedyOptions
    {
        std::size_t maxIterations{1000};
        unsigned threads{0}; ///< candidate evaluation threads; 0 = hardware concurrency
        NeighbourhoodEvaluation evaluation{NeighbourhoodEvaluation::PrefixTree};
        /// When set, a chosen candidate whose motion from the current configuration is invalid is
        /// excluded and the choice made again among the rest (the thesis checked states only).
        MotionCheck motionValid;
    };

    struct GreedyResult
    {
        std::vector<Candidate> path; ///< every chosen configuration; the start is not included
        GreedyStop stop{GreedyStop::NoMove};
        std::size_t evaluations{0}; ///< candidates evaluated
        unsigned workers{1};        ///< threads that evaluated the neighbourhoods
    };

    /// Walks from `start` (its xyz and shape) until a stop rule of docs/planners.md fires. Each iteration
    /// evaluates every lattice candidate, scores them (eq. 58-60, 48) and takes the least total,
    /// the current configuration being the initial best and a later candidate winning ties.
    GreedyResult greedyWalk(const PotentialField &field, const EndpointLattice &lattice, const Candidate &start,
                            const GreedyOptions &options, const std::function<bool()> &terminate = {});

    /// The thesis' choice rule (docs/planners.md): the candidate `current` is the initial best; scanning in
    /// order, a valid candidate whose total is smaller or equal replaces it.
    std::size_t chooseCandidate(const std::vector<Candidate> &candidates, std::size_t current);

    /// Evaluates every candidate of the neighbourhood of the lattice point `k` (3 integers per
    /// section) around `origin`, in parallel over `threads` (0 = hardware concurrency; small
    /// neighbourhoods use fewer), then scores them.
    void evaluateNeighbourhood(const PotentialField &field, const EndpointLattice &lattice, const Points &origin,
                               const std::vector<Eigen::Vector3i> &k, const Shape &currentShape, unsigned threads,
                               std::vector<Candidate> &out,
                               NeighbourhoodEvaluation how = NeighbourhoodEvaluation::PrefixTree);
    /// The same on the workers of `team`, all of them.
    void evaluateNeighbourhood(const PotentialField &field, const EndpointLattice &lattice, const Points &origin,
                               const std::vector<Eigen::Vector3i> &k, const Shape &currentShape, WorkerTeam &team,
                               std::vector<Candidate> &out,
                               NeighbourhoodEvaluation how = NeighbourhoodEvaluation::PrefixTree);
} // namespace crplan
