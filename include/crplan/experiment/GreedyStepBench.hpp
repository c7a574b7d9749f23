#pragma once
// `crplan perf --kind greedy-step SCENE`: the time of one greedy potential-planner iteration
// (evaluate and score every lattice candidate, choose), over real iterations of the walk.
#include <nlohmann/json.hpp>

#include <string>

namespace crplan
{
    struct GreedyStepBenchOptions
    {
        std::string scene;
        std::string neighbourhood{"auto"}; ///< full | planar_yz | axis | auto (as the planners' parameter)
        unsigned threads{0}; ///< 0 = hardware concurrency, as the planner
        unsigned iterations{30};  ///< greedy iterations timed (fewer when the walk stops earlier)
        bool perCandidate{false}; ///< the straightforward per-candidate evaluation instead of the prefix tree
    };

    nlohmann::ordered_json benchGreedyStep(const GreedyStepBenchOptions &options);
} // namespace crplan
