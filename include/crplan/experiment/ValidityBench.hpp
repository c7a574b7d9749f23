#pragma once
// `crplan perf --kind validity SCENE`: validity checks (Jones limits + collision, through the
// OMPL checker) per second on random limit-valid states of the scene's robot.
#include <nlohmann/json.hpp>

#include <string>

namespace crplan
{
    struct ValidityBenchOptions
    {
        std::string scene;
        unsigned batch{20000}; ///< checks per thread per timed repeat
        unsigned repeats{25};
        unsigned seed{1};
        unsigned threads{1}; ///< sharing one checker
        bool fcl{false};     ///< every obstacle through FCL instead of the analytic path
    };

    nlohmann::ordered_json benchValidity(const ValidityBenchOptions &options);
} // namespace crplan
