// Loads a robot and the bundled pipe scene with the installed library, checks one
// forward-kinematics value and that the scene's start is valid through the OMPL checker.
#include <crplan/base/PlanningContext.hpp>
#include <crplan/core/Kinematics.hpp>
#include <crplan/scene/RobotLoader.hpp>
#include <crplan/scene/SceneLoader.hpp>

#include <ompl/base/ScopedState.h>

#include <cmath>
#include <iostream>

int main(int argc, char **argv)
{
    if (argc != 3)
        return 2;
    const crplan::Robot robot = crplan::loadRobot(argv[1]);
    const crplan::Points tips = crplan::forwardKinematics(robot, {{30, 0, 0}, {30, 0, 0}, {35, 0, 0}});
    const bool tipOk = std::abs(tips.back().z() - 107.0) < 1e-12;

    const crplan::PlanningContext context(crplan::loadScene(argv[2]));
    ompl::base::ScopedState<> start(context.spaceInformation());
    context.space()->fromShape(context.scene().start.shape, start.get());
    const bool startValid = context.spaceInformation()->isValid(start.get());

    std::cout << "consumer: tip z = " << tips.back().z() << (tipOk ? " (ok)" : " (WRONG)")
              << ", pipe start " << (startValid ? "valid (ok)" : "invalid (WRONG)") << "\n";
    return tipOk && startValid ? 0 : 1;
}
