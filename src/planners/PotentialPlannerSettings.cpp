#include "crplan/planners/PotentialPlannerSettings.hpp"

#include "crplan/base/EndpointGoal.hpp"
#include "crplan/core/Error.hpp"

#include <boost/core/demangle.hpp>

#include <cmath>
#include <typeinfo>

namespace crplan
{
    namespace
    {
        const char *name(AttractiveVariant v)
        {
            return v == AttractiveVariant::Eq49 ? "eq49" : "eq50";
        }

        const char *name(ObstacleVariant v)
        {
            return v == ObstacleVariant::Obs1 ? "obs1" : "obs2";
        }

        /// ParamSet::declareParam takes no range suggestion in OMPL 1.5.2 (only the protected
        /// Planner::declareParam does, for member-function setters), so it is set on the declared
        /// parameter as Planner::declareParam does. `range` follows OMPL's convention
        /// (GenericParam::rangeSuggestion_): "0,1" for bool, "a,b,c" for a choice, "first:step:last".
        template <typename T, typename Setter, typename Getter>
        void declare(ompl::base::ParamSet &params, const std::string &key, const std::string &range, Setter setter,
                     Getter getter)
        {
            params.declareParam<T>(key, std::move(setter), std::move(getter));
            params[key].setRangeSuggestion(range);
        }
    } // namespace

    void declarePotentialParams(ompl::base::Planner &planner, PotentialPlannerSettings &s)
    {
        auto &params = planner.params();
        auto &w = s.potential.weights;
        // The eq. 48 weights are ≥ 0; the thesis' sweep keeps (α, β, λ) a unit vector (docs/potentials.md §6).
        declare<double>(
            params, "alpha", "0.:0.01:1.", [&w](double v) { w.alpha = v; }, [&w] { return w.alpha; });
        declare<double>(
            params, "beta", "0.:0.01:1.", [&w](double v) { w.beta = v; }, [&w] { return w.beta; });
        declare<double>(
            params, "lambda", "0.:0.01:1.", [&w](double v) { w.lambda = v; }, [&w] { return w.lambda; });
        declare<double>(
            params, "step", "0.1:0.5:50.",
            [&s](double v)
            {
                if (!(v > 0.0) || !std::isfinite(v))
                    throw InputError("step must be a finite number > 0");
                s.step = v;
            },
            [&s] { return s.step; });
        declare<std::string>(
            params, "neighbourhood", "auto,full,planar_yz,axis",
            [&s](const std::string &v)
            {
                if (v != "auto")
                    parseNeighbourhood(v); // validates
                s.neighbourhood = v;
            },
            [&s] { return s.neighbourhood; });
        declare<std::string>(
            params, "attractive", "eq49,eq50",
            [&s](const std::string &v) { s.potential.attractive = parseAttractiveVariant(v); },
            [&s] { return std::string(name(s.potential.attractive)); });
        declare<std::string>(
            params, "obstacle", "obs1,obs2",
            [&s](const std::string &v) { s.potential.obstacle = parseObstacleVariant(v); },
            [&s] { return std::string(name(s.potential.obstacle)); });
        declare<int>(
            params, "k", "2:2:10",
            [&s](int v)
            {
                if (v <= 0 || v % 2 != 0)
                    throw InputError("k must be a positive even integer (eq. 55)");
                s.potential.k = v;
            },
            [&s] { return s.potential.k; });
        declare<unsigned>(
            params, "max_iterations", "1:1000000", [&s](unsigned v) { s.maxIterations = v; },
            [&s] { return unsigned(s.maxIterations); });
        declare<bool>(
            params, "thesis_compat", "0,1",
            [&s](bool v)
            {
                s.thesisCompat = v;
                // The thesis' own IK (docs/planners.md §3).
                s.potential.ik = v ? IkVariant::Thesis : IkVariant::HalfAngle;
            },
            [&s] { return s.thesisCompat; });
        declare<unsigned>(
            params, "threads", "0:64", [&s](unsigned v) { s.threads = v; }, [&s] { return s.threads; });
    }

    EndpointLattice latticeFor(const ShapeStateSpace &space, const PotentialPlannerSettings &settings,
                               Neighbourhood automatic)
    {
        const bool planar = space.motionMode() == MotionMode::PlanarYZ;
        Neighbourhood chosen = automatic;
        if (settings.neighbourhood != "auto")
            chosen = parseNeighbourhood(settings.neighbourhood);
        else if (planar && automatic == Neighbourhood::Full)
            chosen = Neighbourhood::PlanarYZ;
        if (planar && chosen == Neighbourhood::Full)
            throw InputError("neighbourhood 'full' moves out of the plane of a planar_yz scene");
        return EndpointLattice(space.robot().size(), settings.step, chosen, space.robot().base().rotation());
    }

    std::unique_ptr<ObstaclePotential> obstacleTermFor(const CollisionWorld &world,
                                                       const PotentialPlannerSettings &settings)
    {
        return settings.thesisCompat ? makeThesisPotential(world, settings.potential.obstacle)
                                     : makeClearancePotential(world, settings.potential.obstacle);
    }

    PotentialProblem potentialProblem(const ShapeStateSpace &space, const ompl::base::ProblemDefinition &pdef,
                                      const std::string &user)
    {
        const ompl::base::Goal *given = pdef.getGoal().get();
        if (given == nullptr)
            throw InputError(user + ": no goal is set; a crplan::EndpointGoal is needed");
        const auto *goal = dynamic_cast<const EndpointGoal *>(given);
        if (goal == nullptr)
            throw InputError(user + ": the goal (" + boost::core::demangle(typeid(*given).name()) +
                             ") is not a crplan::EndpointGoal (target end-points and tolerance)");
        if (pdef.getStartStateCount() != 1)
            throw InputError(user + ": exactly one start state is needed (the problem has " +
                             std::to_string(pdef.getStartStateCount()) + ")");
        PotentialProblem problem;
        problem.start.shape = space.toShape(pdef.getStartState(0));
        problem.start.xyz = forwardKinematics(space.robot(), problem.start.shape);
        problem.start.valid = true;
        problem.goal = goal->endpoints();
        problem.tolerance = goal->getThreshold();
        return problem;
    }
} // namespace crplan
