#include "crplan/experiment/ThesisExperiment.hpp"

#include "crplan/base/TimeLimit.hpp"
#include "crplan/core/BackboneSampler.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/io/ExactDecimal.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/experiment/PlanRunner.hpp"
#include "crplan/planners/PlannerRegistry.hpp"
#include "crplan/scene/SceneLoader.hpp"
#include "crplan/planners/PotentialPlannerSettings.hpp"

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <set>
#include <thread>

namespace crplan
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        double secondsSince(Clock::time_point start)
        {
            return std::chrono::duration<double>(Clock::now() - start).count();
        }

        /// The planner settings of one run, as `crplan plan --set` would give them.
        PlanRequest requestFor(const SweepSettings &s, const PotentialWeights &w)
        {
            PlanRequest request;
            request.planner = "greedy_potential";
            request.waypoints = s.waypoint;
            request.timePerLeg = maxTimeLimit; // the iteration cap ends a leg, as in the thesis
            request.parameters = {
                {"alpha", io::exactDecimal(w.alpha)},
                {"beta", io::exactDecimal(w.beta)},
                {"lambda", io::exactDecimal(w.lambda)},
                {"step", io::exactDecimal(s.step)},
                {"neighbourhood", s.experiment == ThesisExperiment::Planar ? "planar_yz" : "full"},
                {"attractive", s.attractive},
                {"obstacle", s.obstacle},
                {"thesis_compat", s.thesisCompat ? "1" : "0"},
                {"threads", "1"},
                {"max_iterations", std::to_string(s.maxIterations)},
            };
            return request;
        }

        /// U_obs per configuration for η2/η3: the OBS1 term of the body model the run used.
        std::unique_ptr<ObstaclePotential> measuringTerm(const PlanningContext &context, bool thesisCompat)
        {
            PotentialPlannerSettings settings;
            settings.thesisCompat = thesisCompat;
            settings.potential.obstacle = ObstacleVariant::Obs1;
            return obstacleTermFor(context.world(), settings);
        }

        /// A leg's path holds its start and then every configuration it recorded.
        std::size_t recordedStates(const std::vector<LegResult> &legs, std::size_t leg)
        {
            return leg < legs.size() && legs[leg].states > 0 ? legs[leg].states - 1 : 0;
        }

        /// Re-validation under the thesis' own body model (docs/planners.md "thesis compatibility"): every
        /// configuration within the Jones limits and clear of contact by the thesis' obstacle term
        /// (it checked configurations only, not the motions between them). Empty when valid.
        std::string revalidateAsThesis(const Robot &robot, const std::vector<Shape> &path,
                                       const ObstaclePotential &thesisTerm)
        {
            const BackboneSampler sampler;
            for (std::size_t k = 0; k < path.size(); ++k)
            {
                if (!withinLimits(robot, path[k].data()))
                    return "state " + std::to_string(k) + " is outside the Jones limits";
                if (!std::isfinite(thesisTerm.evaluate(path[k].data(), sampler.sample(robot, path[k]))))
                    return "state " + std::to_string(k) + " touches an obstacle (thesis point-sample body)";
            }
            return {};
        }

        double leastClearance(const CollisionWorld &world, const std::vector<Shape> &path)
        {
            double least = std::numeric_limits<double>::infinity();
            for (const Shape &shape : path)
                least = std::min(least, world.clearance(shape.data()));
            return least;
        }

        SweepRun runOne(const Scene &scene, const SweepSettings &settings, std::size_t index,
                        const PotentialWeights &weights)
        {
            const Clock::time_point started = Clock::now();
            // Each run has its own context: nothing is shared between concurrent runs.
            const auto context = std::make_shared<const PlanningContext>(scene);
            const PlanResult plan = planScene(context, requestFor(settings, weights));
            SweepRun run;
            run.index = index;
            run.weights = weights;
            run.statesLeg1 = recordedStates(plan.legs, 0);
            run.statesLeg2 = recordedStates(plan.legs, 1);
            run.goalDistance = plan.goalDistance;
            run.reachedGoal = plan.goalDistance <= scene.goalTolerance;
            const auto obstacleTerm = measuringTerm(*context, settings.thesisCompat);
            run.capsuleInvalidReason = plan.invalidReason;
            run.invalidReason = settings.thesisCompat ? revalidateAsThesis(scene.robot, plan.path, *obstacleTerm)
                                                      : plan.invalidReason;
            run.revalidated = run.invalidReason.empty();
            run.measures = measurePath(scene.robot, plan.path, *obstacleTerm);
            run.minClearance = leastClearance(context->world(), plan.path);
            run.time = secondsSince(started);
            return run;
        }

        std::string sceneFileOf(ThesisExperiment experiment)
        {
            return bundledFile(experiment == ThesisExperiment::Planar ? "octarm6_pipe_planar.yaml"
                                                                      : "octarm6_pipe.yaml");
        }

        /// The experiment's scene with the sweep's safety margin.
        Scene sweepScene(const SweepSettings &settings)
        {
            Scene scene = loadScene(sceneFileOf(settings.experiment));
            if (settings.safetyMargin)
                scene.safetyMargin = *settings.safetyMargin;
            return scene;
        }
    } // namespace

    std::vector<PotentialWeights> thesisWeights()
    {
        std::vector<PotentialWeights> weights;
        for (int i = 1; i <= 7; ++i)
            for (int j = 0; j <= 8; ++j)
            {
                const double a = i * M_PI / 16.0, b = j * M_PI / 16.0;
                weights.push_back({std::cos(a) * std::cos(b), std::cos(a) * std::sin(b), std::sin(a)});
            }
        weights.push_back({0.0, 0.0, 1.0});
        return weights;
    }

    ThesisExperiment parseThesisExperiment(const std::string &name)
    {
        if (name == "planar")
            return ThesisExperiment::Planar;
        if (name == "spatial")
            return ThesisExperiment::Spatial;
        throw InputError("experiment '" + name + "': expected planar or spatial");
    }

    const char *toString(ThesisExperiment experiment)
    {
        return experiment == ThesisExperiment::Planar ? "planar" : "spatial";
    }

    std::size_t SweepResult::validCount() const
    {
        std::size_t count = 0;
        for (const SweepRun &run : runs)
            count += run.valid();
        return count;
    }

    bool SweepRun::grazing() const
    {
        return valid() && minClearance < kGrazingClearance;
    }

    std::size_t SweepResult::grazingCount() const
    {
        return std::size_t(std::count_if(runs.begin(), runs.end(), [](const SweepRun &run) { return run.grazing(); }));
    }

    std::vector<std::size_t> sweepIndices(const SweepSettings &settings)
    {
        const std::size_t available = thesisWeights().size();
        if (settings.weights.empty())
        {
            std::vector<std::size_t> all(available);
            for (std::size_t i = 0; i < available; ++i)
                all[i] = i;
            return all;
        }
        std::set<std::size_t> seen;
        for (std::size_t i : settings.weights)
        {
            if (i >= available)
                throw InputError("weight index " + std::to_string(i) + " is out of range: there are " +
                                 std::to_string(available) + " weight vectors (0 … " +
                                 std::to_string(available - 1) + ")");
            if (!seen.insert(i).second)
                throw InputError("weight index " + std::to_string(i) + " is given twice");
        }
        return {seen.begin(), seen.end()}; // weight order, however they were given
    }

    unsigned sweepThreads(const SweepSettings &settings)
    {
        const unsigned wanted = settings.threads > 0 ? settings.threads : std::thread::hardware_concurrency();
        return unsigned(std::clamp<std::size_t>(wanted, 1, sweepIndices(settings).size()));
    }

    void checkSweepSettings(const SweepSettings &settings)
    {
        if (!(settings.step > 0.0) || !std::isfinite(settings.step))
            throw InputError("step " + io::exactDecimal(settings.step) + " must be a finite number > 0");
        if (settings.safetyMargin && (!std::isfinite(*settings.safetyMargin) || *settings.safetyMargin < 0.0))
            throw InputError("safety margin " + io::exactDecimal(*settings.safetyMargin) + " must be a finite number >= 0");
        sweepIndices(settings);
        // The planner's own parameter setters check the rest (potential variants); the context
        // checks that start, waypoint and goal keep the margin.
        const auto context = std::make_shared<const PlanningContext>(sweepScene(settings));
        setPlannerParameters(*makePlanner("greedy_potential", context->spaceInformation()),
                             requestFor(settings, thesisWeights().front()).parameters);
    }

    double sweepSafetyMargin(const SweepSettings &settings)
    {
        return settings.safetyMargin ? *settings.safetyMargin : sweepScene(settings).safetyMargin;
    }

    SweepResult runThesisSweep(const SweepSettings &settings, const SweepProgress &progress)
    {
        checkSweepSettings(settings);
        const std::vector<PotentialWeights> weights = thesisWeights();
        const std::vector<std::size_t> indices = sweepIndices(settings);
        const Scene scene = sweepScene(settings);

        const Clock::time_point started = Clock::now();
        SweepResult result;
        result.runs.resize(indices.size());
        std::vector<std::exception_ptr> failures(indices.size());
        std::mutex reporting;
        std::size_t done = 0;
        {
            boost::asio::thread_pool pool(sweepThreads(settings));
            for (std::size_t k = 0; k < indices.size(); ++k)
                boost::asio::post(pool,
                                  [&, k]
                                  {
                                      try
                                      {
                                          result.runs[k] = runOne(scene, settings, indices[k], weights[indices[k]]);
                                      }
                                      catch (...)
                                      {
                                          failures[k] = std::current_exception();
                                          return;
                                      }
                                      const std::lock_guard<std::mutex> lock(reporting);
                                      if (progress)
                                          progress(result.runs[k], ++done, indices.size());
                                  });
            pool.join();
        }
        for (const std::exception_ptr &failure : failures)
            if (failure)
                std::rethrow_exception(failure);
        result.time = secondsSince(started);
        return result;
    }
} // namespace crplan
