// `crplan problems generate FAMILY … -o DIR` and `crplan problems list DIR`: generated benchmark
// problem sets (docs/problems.md).
#include "CliSupport.hpp"
#include "Commands.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/problems/ProblemGenerator.hpp"

#include <memory>
#include <sstream>

namespace crplan::cli
{
    namespace
    {
        struct GenerateOptions
        {
            GenerationRequest request;
            std::vector<std::string> parameters; ///< key=value
            std::string out;
            bool json{false};
        };

        std::map<std::string, std::string> parseParameters(const std::vector<std::string> &given)
        {
            std::map<std::string, std::string> parameters;
            for (const std::string &item : given)
            {
                const std::size_t eq = item.find('=');
                if (eq == std::string::npos || eq == 0)
                    throw InputError("--param '" + item + "': expected key=value");
                if (!parameters.emplace(item.substr(0, eq), item.substr(eq + 1)).second)
                    throw InputError("--param " + item.substr(0, eq) + ": given twice");
            }
            return parameters;
        }

        nlohmann::ordered_json manifestJson(const ProblemManifest &m)
        {
            nlohmann::ordered_json problems = nlohmann::ordered_json::array();
            for (std::size_t i = 0; i < m.problems.size(); ++i)
            {
                const ProblemRecord &p = m.problems[i];
                problems.push_back({{"name", p.name},
                                    {"scene", m.scenePath(i)},
                                    {"seed", p.seed},
                                    {"feasible", p.feasibility.feasible},
                                    {"planner", p.feasibility.planner},
                                    {"iterations", p.feasibility.iterations},
                                    {"time_s", p.feasibility.seconds}});
            }
            return {{"family", m.family}, {"robot", m.robot},       {"seed", m.seed},
                    {"parameters", m.parameters}, {"directory", m.directory}, {"problems", problems}};
        }

        std::string manifestSummary(const ProblemManifest &m)
        {
            std::ostringstream text;
            std::size_t feasible = 0;
            for (const ProblemRecord &p : m.problems)
            {
                feasible += p.feasibility.feasible;
                text << p.name << ": " << p.scene << ", ";
                if (p.feasibility.planner.empty())
                    text << "feasibility not tried\n";
                else
                    text << (p.feasibility.feasible ? "feasible" : "unknown") << " (" << p.feasibility.planner << ", "
                         << p.feasibility.iterations << " iterations, " << p.feasibility.seconds << " s)\n";
            }
            text << m.family << " for " << m.robot << ", seed " << m.seed << ": " << feasible << " of "
                 << m.problems.size() << " problems certified feasible, in " << m.directory << "\n";
            return text.str();
        }

        void addGenerate(CLI::App &problems)
        {
            auto o = std::make_shared<GenerateOptions>();
            CLI::App *cmd = problems.add_subcommand("generate", "generate a problem set of one family");
            cmd->add_option("family", o->request.family, "pipes, shelf, clutter, opening or scan")->required();
            cmd->add_option("--robot", o->request.robot, "a bundled robot (octarm6, two_section, four_section) or a robot file");
            cmd->add_option("--count", o->request.count, "problems (default 10)");
            cmd->add_option("--seed", o->request.seed, "the set's seed (default 1)");
            cmd->add_option("--param", o->parameters, "a family parameter, key=value (docs/problems.md)");
            cmd->add_option("--feasibility-planner", o->request.feasibility.planner,
                            "the planner that tries each problem (default RRTConnect)");
            cmd->add_option("--feasibility-iterations", o->request.feasibility.iterations,
                            "its iterations per problem (default 20000)")
                ->check(CLI::PositiveNumber);
            cmd->add_flag("!--no-feasibility", o->request.feasibility.enabled, "leave every problem's feasibility unknown");
            cmd->add_option("-o,--out", o->out, "output directory (scenes, maps, manifest.yaml)")->required();
            cmd->add_flag("--json", o->json, "print the manifest as JSON");
            cmd->callback(
                [o]
                {
                    o->request.parameters = parseParameters(o->parameters);
                    const ProblemManifest m = generateProblemSet(o->request, o->out);
                    emit(o->json, manifestJson(m), manifestSummary(m));
                });
        }

        void addList(CLI::App &problems)
        {
            auto dir = std::make_shared<std::string>();
            auto json = std::make_shared<bool>(false);
            CLI::App *cmd = problems.add_subcommand("list", "list a problem set's problems and their feasibility");
            cmd->add_option("dir", *dir, "a problem set's folder or its manifest.yaml")->required();
            cmd->add_flag("--json", *json, "as JSON");
            cmd->callback(
                [dir, json]
                {
                    const ProblemManifest m = loadProblemManifest(*dir);
                    emit(*json, manifestJson(m), manifestSummary(m));
                });
        }
    } // namespace

    void addProblemsCommand(CLI::App &app)
    {
        CLI::App *problems = app.add_subcommand("problems", "generated benchmark problem sets (docs/problems.md)");
        problems->require_subcommand(1);
        addGenerate(*problems);
        addList(*problems);
    }
} // namespace crplan::cli
