// The potential planners as plain OMPL planners (docs/planners.md §5): made from a SpaceInformationPtr
// alone, they find robot, obstacles, start and target through OMPL's own objects, name what is
// missing or of the wrong type, and plan through ompl::geometric::SimpleSetup exactly as through
// crplan's plan runner.
#include "crplan/base/ArmMotionValidator.hpp"
#include "crplan/base/ArmValidityChecker.hpp"
#include "crplan/base/EndpointGoal.hpp"
#include "crplan/experiment/PlanRunner.hpp"
#include "crplan/planners/BestFirstPotential.hpp"
#include "crplan/planners/GreedyPotential.hpp"
#include "crplan/scene/DataDirectories.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include "InputErrors.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <gtest/gtest.h>

#include <vector>

using namespace crplan;

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    template <typename P> ob::PlannerPtr allocate(const ob::SpaceInformationPtr &si)
    {
        return std::make_shared<P>(si);
    }

    struct Allocator
    {
        std::string name;
        ob::PlannerAllocator allocate;
    };

    /// Both potential planners, as OMPL allocators.
    const std::vector<Allocator> &potentialPlanners()
    {
        static const std::vector<Allocator> planners = {{"greedy_potential", allocate<GreedyPotential>},
                                                        {"best_first_potential", allocate<BestFirstPotential>}};
        return planners;
    }

    /// A scene's start → goal problem in OMPL's own terms, without a PlanningContext: ShapeStateSpace,
    /// SimpleSetup, the start state and the EndpointGoal; the validity checker is left to the test.
    struct PlainProblem
    {
        explicit PlainProblem(const std::string &sceneFile)
            : scene(loadScene(bundledFile(sceneFile)))
            , space(std::make_shared<ShapeStateSpace>(scene.robot, scene.motionMode))
            , ss(space)
        {
            ob::ScopedState<> start(space);
            space->fromShape(scene.start.shape, start.get());
            ss.setStartState(start);
            ss.setGoal(std::make_shared<EndpointGoal>(ss.getSpaceInformation(), scene.goal.xyz, scene.goalTolerance));
        }

        /// The checks crplan plans with (PlanningContext's defaults).
        void setArmChecks()
        {
            const ob::SpaceInformationPtr &si = ss.getSpaceInformation();
            const auto world = std::make_shared<const CollisionWorld>(scene);
            si->setStateValidityChecker(std::make_shared<ArmValidityChecker>(si, world));
            si->setMotionValidator(std::make_shared<ArmMotionValidator>(si));
        }

        Scene scene;
        std::shared_ptr<ShapeStateSpace> space;
        og::SimpleSetup ss;
    };

    std::vector<Shape> shapesOf(const ShapeStateSpace &space, const og::PathGeometric &path)
    {
        std::vector<Shape> shapes;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            shapes.push_back(space.toShape(path.getState(i)));
        return shapes;
    }

    void expectSameShapes(const std::vector<Shape> &a, const std::vector<Shape> &b)
    {
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t k = 0; k < a.size(); ++k)
            for (std::size_t i = 0; i < a[k].size(); ++i)
            {
                EXPECT_EQ(a[k][i].s, b[k][i].s) << "state " << k << ", section " << i;
                EXPECT_EQ(a[k][i].kappa, b[k][i].kappa) << "state " << k << ", section " << i;
                EXPECT_EQ(a[k][i].phi, b[k][i].phi) << "state " << k << ", section " << i;
            }
    }
} // namespace

TEST(PlainOmpl, PotentialPlannersAreMadeFromTheSpaceInformationAlone)
{
    PlainProblem problem("octarm6_pipe_planar.yaml");
    for (const Allocator &p : potentialPlanners())
    {
        const ob::PlannerPtr planner = p.allocate(problem.ss.getSpaceInformation());
        EXPECT_EQ(planner->getName(), p.name);
        EXPECT_TRUE(planner->getSpecs().approximateSolutions) << p.name;
        std::vector<std::string> params;
        planner->params().getParamNames(params);
        EXPECT_GE(params.size(), 11u) << p.name;
        for (const std::string &param : params)
            EXPECT_FALSE(planner->params()[param].getRangeSuggestion().empty()) << p.name << " " << param;
    }
}

TEST(PlainOmpl, ASpaceOtherThanAShapeStateSpaceIsAClearError)
{
    const auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(9));
    for (const Allocator &p : potentialPlanners())
        test::expectInputError([&] { p.allocate(si); }, {p.name, "'RealVector", "is not a ShapeStateSpace"});
}

TEST(PlainOmpl, AValidityCheckerOtherThanAnArmValidityCheckerIsAClearError)
{
    for (const Allocator &p : potentialPlanners())
    {
        PlainProblem problem("octarm6_pipe_planar.yaml");
        const ob::SpaceInformationPtr &si = problem.ss.getSpaceInformation();
        const ob::PlannerPtr planner = p.allocate(si);
        test::expectInputError([&] { planner->setup(); },
                               {p.name, "no state validity checker", "crplan::ArmValidityChecker"});
        EXPECT_FALSE(planner->isSetup()) << p.name;

        problem.ss.setStateValidityChecker([](const ob::State *) { return true; });
        problem.ss.setPlanner(planner);
        test::expectInputError([&] { problem.ss.setup(); }, {p.name, "is not a crplan::ArmValidityChecker"});
        test::expectInputError([&] { problem.ss.solve(1.0); }, {p.name, "is not a crplan::ArmValidityChecker"});
    }
}

TEST(PlainOmpl, AGoalOtherThanAnEndpointGoalIsAClearError)
{
    PlainProblem problem("octarm6_pipe_planar.yaml");
    problem.setArmChecks();
    ob::ScopedState<> goal(problem.space);
    problem.space->fromShape(problem.scene.goal.shape, goal.get());
    problem.ss.setGoalState(goal);
    for (const Allocator &p : potentialPlanners())
    {
        problem.ss.setPlanner(p.allocate(problem.ss.getSpaceInformation()));
        test::expectInputError([&] { problem.ss.solve(1.0); },
                               {p.name, "ompl::base::GoalState", "is not a crplan::EndpointGoal"});
    }
}

TEST(PlainOmpl, SimpleSetupGivesThePlanRunnersPath)
{
    // The planner is made before the checks are set, as OMPL allows: they are found at setup().
    for (const Allocator &p : potentialPlanners())
    {
        PlainProblem plain("octarm6_pipe_planar.yaml");
        plain.ss.setPlanner(p.allocate(plain.ss.getSpaceInformation()));
        plain.setArmChecks();
        const ob::PlannerStatus status = plain.ss.solve(120.0); // both searches end by themselves
        ASSERT_TRUE(plain.ss.haveSolutionPath()) << p.name;

        PlanRequest request;
        request.planner = p.name;
        request.waypoints = false;
        request.timePerLeg = 120.0;
        const PlanResult runner = planScene(std::make_shared<const PlanningContext>(plain.scene), request);
        EXPECT_EQ(status == ob::PlannerStatus::EXACT_SOLUTION, runner.status == PlanStatus::Exact) << p.name;
        expectSameShapes(shapesOf(*plain.space, plain.ss.getSolutionPath()), runner.path);
    }
}
