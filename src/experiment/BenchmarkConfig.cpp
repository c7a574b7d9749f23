#include "crplan/experiment/BenchmarkConfig.hpp"

#include "crplan/base/TimeLimit.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/problems/ProblemManifest.hpp"
#include "crplan/io/YamlFields.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <regex>

namespace crplan
{
    namespace
    {
        namespace fs = std::filesystem;

        /// Experiment names become file names: keep them to one plain path component.
        std::string readName(const yaml::Field &field)
        {
            const std::string name = field.toString();
            if (!std::regex_match(name, std::regex("[A-Za-z0-9_.-]+")) || name == "." || name == "..")
                field.fail("expected a name of letters, digits, '_', '-' and '.'");
            return name;
        }

        std::string readLeg(const yaml::Field &field)
        {
            const std::string leg = field.toString();
            if (leg != "goal" && !std::regex_match(leg, std::regex(R"(waypoints\[[0-9]{1,9}\])")))
                field.fail("expected 'goal' or 'waypoints[i]' (i of at most 9 digits)");
            return leg;
        }

        /// OMPL parameters are set from text; scalars pass through, NaN is refused here.
        std::string readParameterValue(const yaml::Field &field)
        {
            const std::string text = field.toString();
            double number = 0.0;
            if (YAML::convert<double>::decode(field.node, number) && std::isnan(number))
                field.fail("expected a value, not NaN");
            return text;
        }

        BenchmarkPlanner readPlanner(const yaml::Field &field)
        {
            field.expectKeys({"planner", "label", "parameters"});
            BenchmarkPlanner p;
            p.planner = field.child("planner").toString();
            p.label = field.has("label") ? readName(field.child("label")) : p.planner;
            if (field.has("parameters"))
            {
                const yaml::Field parameters = field.child("parameters");
                parameters.expectMap();
                for (const auto &entry : parameters.node)
                {
                    const std::string key = entry.first.as<std::string>();
                    p.parameters[key] = readParameterValue(parameters.child(key));
                }
            }
            p.where = field.path();
            return p;
        }

        std::vector<BenchmarkPlanner> readPlanners(const yaml::Field &field)
        {
            if (field.size() == 0)
                field.fail("expected at least one planner");
            std::vector<BenchmarkPlanner> planners;
            for (std::size_t i = 0; i < field.size(); ++i)
            {
                planners.push_back(readPlanner(field.item(i)));
                for (std::size_t j = 0; j < i; ++j)
                    if (planners[j].label == planners[i].label)
                        throw InputError(planners[i].where + ": label '" + planners[i].label + "' repeats " +
                                         planners[j].where + "'s (give each entry its own `label`)");
            }
            return planners;
        }

        template <typename Integer> Integer readAtLeastOne(const yaml::Field &field)
        {
            long long value = 0;
            if (!field.node.IsScalar() || !YAML::convert<long long>::decode(field.node, value))
                field.fail("expected an integer");
            if (value < 1 || static_cast<unsigned long long>(value) > std::numeric_limits<Integer>::max())
                field.fail("must be an integer from 1 to " + std::to_string(std::numeric_limits<Integer>::max()));
            return static_cast<Integer>(value);
        }

        /// `problems: DIR` or a list of them: each a problem set's folder or manifest, relative to the file.
        void readProblemSets(const yaml::Field &field, const std::string &directory, BenchmarkConfig &config)
        {
            std::vector<yaml::Field> sets;
            if (field.node.IsSequence())
                for (std::size_t i = 0; i < field.size(); ++i)
                    sets.push_back(field.item(i));
            else
                sets.push_back(field);
            if (sets.empty())
                field.fail("expected a problem set's folder or a list of them");
            for (const yaml::Field &set : sets)
            {
                const fs::path given = set.toString();
                const fs::path path = given.is_absolute() ? given : fs::path(directory) / given;
                ProblemManifest manifest;
                try
                {
                    manifest = loadProblemManifest(path.string());
                }
                catch (const InputError &e)
                {
                    set.fail(e.what());
                }
                config.problemSets.push_back((fs::path(manifest.directory) / manifestFileName).string());
                for (std::size_t i = 0; i < manifest.problems.size(); ++i)
                {
                    const BenchmarkProblem problem{manifest.problems[i].name, manifest.family, manifest.scenePath(i)};
                    for (const BenchmarkProblem &other : config.problems)
                        if (other.name == problem.name)
                            set.fail("problem '" + problem.name + "' is in an earlier problem set too");
                    config.problems.push_back(problem);
                }
            }
            config.scene = config.problems.front().scene;
        }

        BenchmarkConfig configFrom(const yaml::Field &root, const std::string &file, const std::string &directory)
        {
            root.expectKeys({"name", "scene", "problems", "leg", "planners", "runs", "time_limit", "memory_limit", "seed",
                             "objective", "simplify", "interpolation"});
            BenchmarkConfig config;
            config.file = file;
            config.name = readName(root.child("name"));
            if (root.has("problems") == root.has("scene"))
                root.fail("expected either `scene` (one scene) or `problems` (problem sets), not both or neither");
            if (root.has("scene"))
                config.scene = root.child("scene").toExistingFile(directory);
            else
                readProblemSets(root.child("problems"), directory, config);
            if (root.has("leg"))
                config.leg = readLeg(root.child("leg"));
            config.planners = readPlanners(root.child("planners"));
            if (root.has("runs"))
                config.runs = readAtLeastOne<unsigned>(root.child("runs"));
            if (root.has("time_limit"))
            {
                const yaml::Field timeLimit = root.child("time_limit");
                config.timeLimit = timeLimit.toPositive();
                checkTimeLimit(config.timeLimit, timeLimit.path());
            }
            if (root.has("memory_limit"))
                config.memoryLimit = root.child("memory_limit").toPositive();
            if (root.has("seed"))
                config.seed = readAtLeastOne<std::uint32_t>(root.child("seed"));
            if (root.has("objective"))
            {
                const yaml::Field objective = root.child("objective");
                try
                {
                    config.objective = parsePathObjective(objective.toString());
                }
                catch (const InputError &e)
                {
                    throw InputError(objective.path() + ": " + e.what());
                }
            }
            if (root.has("simplify"))
                config.simplify = root.child("simplify").toBool();
            if (root.has("interpolation"))
            {
                const yaml::Field interpolation = root.child("interpolation");
                try
                {
                    config.interpolation = parseShapeInterpolation(interpolation.toString(), interpolation.path());
                }
                catch (const InputError &)
                {
                    interpolation.fail("unknown interpolation (expected actuator or bending)");
                }
            }
            return config;
        }
    } // namespace

    std::size_t problemCount(const BenchmarkConfig &config)
    {
        return config.problems.empty() ? 1 : config.problems.size();
    }

    unsigned totalRuns(const BenchmarkConfig &config)
    {
        const unsigned long long runs = static_cast<unsigned long long>(config.runs) * problemCount(config);
        if (runs > std::numeric_limits<unsigned>::max())
            throw InputError(config.file + ": runs: " + std::to_string(config.runs) + " runs of " +
                             std::to_string(problemCount(config)) + " problems are too many");
        return unsigned(runs);
    }

    BenchmarkConfig loadBenchmarkConfig(const std::string &path)
    {
        return configFrom(yaml::loadFile(path), path, fs::path(path).parent_path());
    }

    BenchmarkConfig parseBenchmarkConfig(const std::string &text, const std::string &name,
                                         const std::string &directory)
    {
        return configFrom(yaml::loadText(text, name), name, directory);
    }
} // namespace crplan
