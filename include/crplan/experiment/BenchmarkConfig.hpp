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

    /// One problem of a problem set (docs/problems.md): its scene, and the names runs record.
    struct BenchmarkProblem
    {
        std::string name;   ///< the run property "problem TEXT"
        std::string family; ///< the run property "family TEXT"
        std::string scene;  ///< absolute path
    };

    struct BenchmarkConfig
    {
        std::string file;  ///< the benchmark file itself, for messages
        std::string name;  ///< the experiment's name; output files are DIR/<name>.*
        std::string scene; ///< absolute path of the scene file (a problem set's: its first problem's)
        /// `problems:` instead of `scene:`: the problem sets' manifests (absolute) and their problems,
        /// each benchmarked start → goal with `runs` runs per planner. Empty for one scene.
        std::vector<std::string> problemSets;
        std::vector<BenchmarkProblem> problems;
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

    /// The problems benchmarked: the problem sets' or the one scene (name and family empty).
    std::size_t problemCount(const BenchmarkConfig &config);

    /// Runs per planner over all problems: runs × problemCount. Run r is run r mod runs of
    /// problem r / runs.
    unsigned totalRuns(const BenchmarkConfig &config);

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
