// `crplan perf --kind K`: median cost of the library's hot operations, measured in-process.
#include "CliSupport.hpp"
#include "Commands.hpp"
#include "crplan/experiment/GreedyStepBench.hpp"
#include "OptionRanges.hpp"
#include "crplan/experiment/ValidityBench.hpp"

#include "crplan/base/TimeLimit.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/experiment/PlanProfile.hpp"
#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/RobotLoader.hpp"
#include "crplan/base/ShapeSampling.hpp"

#include <ompl/util/RandomNumbers.h>

#include <time.h>

#include <algorithm>
#include <functional>
#include <iomanip>
#include <memory>
#include <sstream>

namespace crplan::cli
{
    namespace
    {
        struct BenchOptions
        {
            std::string kind;
            std::string robot;
            unsigned sections{0};
            unsigned batch{20000};
            unsigned repeats{25};
            unsigned seed{1};
            bool json{false};
            std::string scene;   ///< validity, greedy-step and plan only
            std::string planner; ///< plan only, as the runs below
            std::vector<std::string> set;
            unsigned runs{20};
            double time{5.0};
            bool waypoints{false};
            unsigned threads{1}; ///< validity; greedy-step when given (else all cores)
            bool fcl{false};     ///< validity only
            GreedyStepBenchOptions greedy; ///< greedy-step only (scene and threads from above)
        };

        /// The robot under test: --robot (default: bundled OctArm VI), its sections repeated
        /// cyclically to --sections when given.
        Robot benchRobot(const BenchOptions &o)
        {
            const Robot base = loadRobot(o.robot.empty() ? bundledFile("robots/octarm6.yaml") : o.robot);
            return o.sections == 0 ? base : withSectionsRepeated(base, o.sections);
        }

        /// CPU time of the calling thread. On a machine shared with other jobs, wall-clock time
        /// would also count the time spent waiting for a core.
        double threadCpuNanoseconds()
        {
            timespec t{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
            return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
        }

        /// Median over `repeats` timings (thread CPU time) of `batch` calls of op(i); ns per call.
        double medianNanoseconds(unsigned batch, unsigned repeats, const std::function<void(unsigned)> &op)
        {
            std::vector<double> times;
            for (unsigned r = 0; r < repeats; ++r)
            {
                const double t0 = threadCpuNanoseconds();
                for (unsigned i = 0; i < batch; ++i)
                    op(i);
                times.push_back((threadCpuNanoseconds() - t0) / batch);
            }
            std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
            return times[times.size() / 2];
        }

        nlohmann::ordered_json benchKinematics(const BenchOptions &o)
        {
            const Robot robot = benchRobot(o);
            const std::size_t n = robot.size();
            ompl::RNG rng(o.seed);
            std::vector<Shape> shapes(o.batch);
            std::vector<Points> points(o.batch);
            for (unsigned i = 0; i < o.batch; ++i)
            {
                shapes[i] = sampleShape(robot, rng);
                points[i] = forwardKinematics(robot, shapes[i]);
            }
            Points out(n);
            Shape solved(n);
            double sink = 0.0;
            std::function<void(unsigned)> op;
            if (o.kind == "fk")
                op = [&](unsigned i) {
                    forwardKinematics(robot, shapes[i].data(), out.data());
                    sink += out[n - 1].z();
                };
            else
                op = [&](unsigned i) {
                    inverseKinematics(robot, points[i].data(), solved.data());
                    sink += solved[n - 1].s;
                };
            const double perCall = medianNanoseconds(o.batch, o.repeats, op);
            return {{"kind", o.kind},
                    {"robot", robot.name()},
                    {"sections", n},
                    {"calls_per_repeat", o.batch},
                    {"repeats", o.repeats},
                    {"clock", "thread CPU time"},
                    {"median_ns_per_call", perCall},
                    {"median_ns_per_section", perCall / double(n)},
                    {"checksum", sink}};
        }

        /// The library's plan profile (experiment/PlanProfile.hpp) behind the options' name for it.
        nlohmann::ordered_json benchPlan(const BenchOptions &o)
        {
            ompl::RNG::setSeed(o.seed); // before the first RNG: the same runs each time
            PlanProfileSettings settings;
            try
            {
                settings.request.planner = plannerEntry(o.planner).name;
            }
            catch (const InputError &e)
            {
                throw InputError(std::string("--planner: ") + e.what());
            }
            checkTimeLimit(o.time, "--time");
            settings.request.parameters = parseSettings(o.set);
            settings.request.timePerLeg = o.time;
            settings.request.waypoints = o.waypoints;
            settings.runs = o.runs;
            nlohmann::ordered_json out = {{"kind", "plan"}, {"scene", o.scene}, {"seed", o.seed},
                                          {"waypoints", o.waypoints}, {"time_limit_s", o.time}};
            out.update(nlohmann::ordered_json::parse(planProfileJson(profilePlan(loadScene(o.scene), settings))));
            return out;
        }

        /// The plan profile's figures, then a line per phase (perf --kind plan without --json).
        std::string describePlan(const nlohmann::ordered_json &r)
        {
            std::ostringstream out;
            out << std::fixed << std::setprecision(3) << r["planner"].get<std::string>() << " on "
                << r["scene"].get<std::string>() << ": " << r["runs"] << " runs, success rate "
                << r["success_rate"].get<double>() << ", median " << r["median_ms"].get<double>() << " ms, p95 "
                << r["p95_ms"].get<double>() << " ms, mean " << r["mean_ms"].get<double>() << " ms (median CPU "
                << r["median_cpu_ms"].get<double>() << " ms); set-up once " << r["context_setup_ms"].get<double>()
                << " ms\n";
            for (const auto &[phase, ms] : r["phases"].items())
                out << "  " << phase << ": mean " << ms["mean_ms"].get<double>() << " ms, median "
                    << ms["median_ms"].get<double>() << " ms, p95 " << ms["p95_ms"].get<double>() << " ms\n";
            return out.str();
        }

        std::string describeMeasurement(const nlohmann::ordered_json &result)
        {
            std::ostringstream out;
            for (const auto &[key, value] : result.items())
                out << key << ": " << value.dump() << "\n";
            return out.str();
        }
    }  // namespace

    void addPerfCommand(CLI::App &app)
    {
        auto o = std::make_shared<BenchOptions>();
        CLI::App *cmd = app.add_subcommand("perf", "measure the median cost of kinematics, validity checks, greedy iterations and whole plans (benchmark runs OMPL benchmarks)");
        cmd->add_option("--kind", o->kind, "what to measure")
            ->required()
            ->check(CLI::IsMember({"fk", "ik", "validity", "greedy-step", "plan"}));
        // No ExistingFile check: loadScene names a missing file as bad input (exit 2).
        cmd->add_option("scene", o->scene, "scene file (--kind validity, greedy-step, plan)");
        cmd->add_option("--planner", o->planner, "planner name (--kind plan; see `crplan planners`)");
        cmd->add_option("--set", o->set, "planner parameter key=value (repeatable; --kind plan), as for plan");
        cmd->add_option("--runs", o->runs, "plans timed after one set-up (--kind plan; default 20)")
            ->check(between(1, 100000));
        cmd->add_option("--time", o->time, "time limit of each plan's legs, seconds (--kind plan; default 5)");
        cmd->add_flag("--waypoints", o->waypoints, "plan through the scene's waypoints (--kind plan; default start to goal)");
        const CLI::Option *threads =
            cmd->add_option("--threads", o->threads,
                            "threads sharing one checker (--kind validity; default 1), evaluating candidates "
                            "(greedy-step; default all cores, as the planner)")
                ->check(between(1, 256));
        cmd->add_flag("--fcl", o->fcl, "every obstacle through FCL (--kind validity)");
        cmd->add_option("--neighbourhood", o->greedy.neighbourhood,
                        "full | planar_yz | axis | auto (--kind greedy-step; default auto)");
        cmd->add_option("--iterations", o->greedy.iterations, "greedy iterations timed (--kind greedy-step)")
            ->check(between(1, 100000));
        cmd->add_flag("--per-candidate", o->greedy.perCandidate,
                      "evaluate every candidate from scratch, not by shared prefixes (--kind greedy-step)");
        cmd->add_option("--robot", o->robot, "robot YAML (default: bundled OctArm VI)")->check(CLI::ExistingFile);
        cmd->add_option("--sections", o->sections, "repeat the robot's sections to this many")
            ->check(between(1, 1000));
        cmd->add_option("--batch", o->batch, "calls per timed repeat")->check(between(1, 10000000));
        cmd->add_option("--repeats", o->repeats, "timed repeats (the median is reported)")
            ->check(between(1, 100000));
        cmd->add_option("--seed", o->seed, "random seed");
        cmd->add_flag("--json", o->json, "print JSON");
        cmd->callback(
            [o, threads]
            {
                const bool needsScene = o->kind == "validity" || o->kind == "greedy-step" || o->kind == "plan";
                if (needsScene == o->scene.empty())
                    throw InputError("perf: a SCENE file is needed by, and only by, --kind validity, greedy-step and plan");
                if ((o->kind == "plan") == o->planner.empty())
                    throw InputError("perf: --planner is needed by, and only by, --kind plan");
                if (o->kind != "plan" && !o->set.empty())
                    throw InputError("perf: --set is only for --kind plan (the planner's parameters)");
                nlohmann::ordered_json result;
                if (o->kind == "plan")
                {
                    result = benchPlan(*o);
                    emit(o->json, result, describePlan(result)); // --json has every run too
                    return;
                }
                if (o->kind == "validity")
                    result = benchValidity({o->scene, o->batch, o->repeats, o->seed, o->threads, o->fcl});
                else if (o->kind == "greedy-step")
                {
                    o->greedy.scene = o->scene;
                    o->greedy.threads = threads->count() ? o->threads : 0;
                    result = benchGreedyStep(o->greedy);
                }
                else
                    result = benchKinematics(*o);
                emit(o->json, result, describeMeasurement(result));
            });
    }
}  // namespace crplan::cli
