#pragma once
// A benchmark file (format: benchmarks/README.md, "OMPL benchmarks"): which scene, which problem
// of it, which planners with which parameters, how many runs, and the limits of each run.
#include "crplan/base/PathObjectives.hpp"
#include "crplan/core/ActuatorInterpolation.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace crplan
{
    struct BenchmarkPlanner
    {
        std::string planner;                           ///< a registered planner name
        std::string label;                             ///< its name in the log (default: `planner`)
        std::map<std::string, std::string> parameters; ///< OMPL parameter name → value
        std::string where;                             ///< "file.yaml: planners[2]", for messages
    };

    struct BenchmarkConfig
    {
        std::string file;  ///< the benchmark file itself, for messages
        std::string name;  ///< the experiment's name; output files are DIR/<name>.*
        std::string scene; ///< absolute path of the scene file
        /// The problem benchmarked: from the scene's start straight to "goal" or to "waypoints[i]".
        std::string leg{"goal"};
        std::vector<BenchmarkPlanner> planners;
        unsigned runs{10};          ///< per planner
        double timeLimit{1.0};      ///< seconds per run
        double memoryLimit{4096.0}; ///< MB per run
        std::uint32_t seed{1};      ///< OMPL's seed; run r's samplers are seeded from seed + r
        PathObjective objective{PathObjective::PathLength};
        bool simplify{false}; ///< let OMPL shortcut each solution before the path measures are taken
        /// The motion model (docs/motion-model.md) instead of the scene's.
        std::optional<ShapeInterpolation> interpolation;
    };

    /// Reads and checks a benchmark file: unknown keys, wrong types, NaN, runs < 1, limits <= 0,
    /// a missing scene file, an unknown objective or leg syntax, duplicate labels all throw
    /// InputError naming the file, the key and the value. Planner and parameter names are checked
    /// when the planners are made (see BenchmarkRun.hpp), with the same kind of message.
    BenchmarkConfig loadBenchmarkConfig(const std::string &path);

    /// As loadBenchmarkConfig, from a benchmark description in `text`: errors name `name` where they
    /// would name the file, and the scene resolves against `directory`.
    BenchmarkConfig parseBenchmarkConfig(const std::string &text, const std::string &name,
                                         const std::string &directory);
} // namespace crplan
