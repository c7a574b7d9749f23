// Loads a robot with the installed library and checks one forward-kinematics value.
#include <crplan/Kinematics.hpp>
#include <crplan/RobotLoader.hpp>

#include <cmath>
#include <iostream>

int main(int argc, char **argv)
{
    if (argc != 2)
        return 2;
    const crplan::Robot robot = crplan::loadRobot(argv[1]);
    const crplan::Points tips = crplan::forwardKinematics(robot, {{30, 0, 0}, {30, 0, 0}, {35, 0, 0}});
    const bool ok = std::abs(tips.back().z() - 107.0) < 1e-12;
    std::cout << "consumer: tip z = " << tips.back().z() << (ok ? " (ok)" : " (WRONG)") << "\n";
    return ok ? 0 : 1;
}
