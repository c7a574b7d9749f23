#include "crplan/planners/GreedyWalk.hpp"

#include "crplan/potential/LatticeKey.hpp"
#include "crplan/planners/detail/PrefixTreeEvaluator.hpp"

#include <algorithm>
#include <set>
#include <thread>

namespace crplan
{
    const char *toString(GreedyStop stop)
    {
        switch (stop)
        {
        case GreedyStop::NoMove:
            return "no move";
        case GreedyStop::Repeat:
            return "repeated configuration";
        case GreedyStop::IterationCap:
            return "iteration cap";
        case GreedyStop::Terminated:
            return "terminated";
        case GreedyStop::Stuck:
            return "no valid candidate";
        }
        return "unknown";
    }

    namespace
    {
        using LatticePoint = std::vector<Eigen::Vector3i>;

        LatticePoint moved(const EndpointLattice &lattice, const LatticePoint &k, std::size_t c)
        {
            LatticePoint next(k.size());
            for (std::size_t i = 0; i < k.size(); ++i)
                next[i] = k[i] + lattice.offset(c, i);
            return next;
        }

        unsigned workerCount(unsigned requested, std::size_t candidates)
        {
            const unsigned available = requested ? requested : std::max(1u, std::thread::hardware_concurrency());
            // Sharing out costs a few µs even with the team awake: a few hundred candidates per worker.
            return unsigned(std::min<std::size_t>(available, std::max<std::size_t>(1, candidates / 256)));
        }

        void evaluateEachCandidate(const PotentialField &field, const EndpointLattice &lattice, const Points &origin,
                                   const LatticePoint &k, const Shape &currentShape, WorkerTeam &team,
                                   std::vector<Candidate> &out)
        {
            const std::size_t n = origin.size();
            out.resize(lattice.size());
            const std::size_t chunk = (out.size() + team.size() - 1) / team.size();
            team.run(
                [&](unsigned w)
                {
                    const std::size_t begin = std::min(out.size(), w * chunk),
                                      end = std::min(out.size(), begin + chunk);
                    for (std::size_t c = begin; c < end; ++c)
                    {
                        Candidate &cand = out[c];
                        cand.xyz.resize(n);
                        for (std::size_t i = 0; i < n; ++i)
                            cand.xyz[i] = lattice.point(origin[i], k[i] + lattice.offset(c, i));
                        field.evaluate(currentShape.data(), cand);
                    }
                });
        }
    } // namespace

    std::size_t chooseCandidate(const std::vector<Candidate> &candidates, std::size_t current)
    {
        std::size_t best = current;
        for (std::size_t c = 0; c < candidates.size(); ++c)
            if (candidates[c].valid && (!candidates[best].valid || candidates[c].total <= candidates[best].total))
                best = c;
        return best;
    }

    void evaluateNeighbourhood(const PotentialField &field, const EndpointLattice &lattice, const Points &origin,
                               const LatticePoint &k, const Shape &currentShape, unsigned threads,
                               std::vector<Candidate> &out, NeighbourhoodEvaluation how)
    {
        WorkerTeam team(workerCount(threads, lattice.size()));
        evaluateNeighbourhood(field, lattice, origin, k, currentShape, team, out, how);
    }

    void evaluateNeighbourhood(const PotentialField &field, const EndpointLattice &lattice, const Points &origin,
                               const LatticePoint &k, const Shape &currentShape, WorkerTeam &team,
                               std::vector<Candidate> &out, NeighbourhoodEvaluation how)
    {
        if (how == NeighbourhoodEvaluation::PrefixTree && detail::prefixTreeApplies(lattice))
            detail::evaluatePrefixTree(field, lattice, origin, k, currentShape, team, out);
        else
            evaluateEachCandidate(field, lattice, origin, k, currentShape, team, out);
        field.score(out);
    }

    GreedyResult greedyWalk(const PotentialField &field, const EndpointLattice &lattice, const Candidate &start,
                            const GreedyOptions &options, const std::function<bool()> &terminate)
    {
        GreedyResult result;
        const Points &origin = start.xyz;
        LatticePoint k(origin.size(), Eigen::Vector3i::Zero());
        Shape shape = start.shape;
        std::set<LatticeKey> recorded;
        std::vector<Candidate> candidates;
        WorkerTeam team(workerCount(options.threads, lattice.size()));
        result.workers = team.size();
        while (true)
        {
            if (result.path.size() >= options.maxIterations)
            {
                result.stop = GreedyStop::IterationCap;
                break;
            }
            if (terminate && terminate())
            {
                result.stop = GreedyStop::Terminated;
                break;
            }
            evaluateNeighbourhood(field, lattice, origin, k, shape, team, candidates, options.evaluation);
            result.evaluations += candidates.size();
            std::size_t best = chooseCandidate(candidates, lattice.currentIndex());
            const Candidate &from = result.path.empty() ? start : result.path.back();
            while (options.motionValid && best != lattice.currentIndex() && candidates[best].valid &&
                   !options.motionValid(from, candidates[best]))
            {
                candidates[best].valid = false;
                best = chooseCandidate(candidates, lattice.currentIndex());
            }
            if (!candidates[best].valid)
            {
                result.stop = GreedyStop::Stuck;
                break;
            }
            const LatticePoint next = moved(lattice, k, best);
            result.path.push_back(candidates[best]);
            if (best == lattice.currentIndex())
            {
                result.stop = GreedyStop::NoMove;
                break;
            }
            if (!recorded.insert(LatticeKey(next)).second)
            {
                result.stop = GreedyStop::Repeat;
                break;
            }
            k = next;
            shape = candidates[best].shape;
        }
        return result;
    }
} // namespace crplan
