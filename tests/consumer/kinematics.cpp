// Uses only crplan::core: the thesis robot in code, forward kinematics, inverse kinematics back,
// and the Jones limits of the result (docs/kinematics.md, docs/jones-limits.md).
#include <crplan/core/JonesLimits.hpp>
#include <crplan/core/Kinematics.hpp>
#include <crplan/core/Robot.hpp>

#include <cmath>
#include <iostream>

int main()
{
    const crplan::Robot robot("OctArm VI", {{28.0, 42.0, 3.0, 6.0, 4.5},
                                            {26.5, 44.0, 3.0, 6.0, 4.5},
                                            {32.5, 53.5, 1.7321, 4.0, 4.5}});
    const crplan::Shape shape{{35.0, 0.01, 0.3}, {33.0, 0.02, -1.0}, {40.0, 0.015, 2.0}};
    const crplan::Points xyz = crplan::forwardKinematics(robot, shape);
    const crplan::Shape back = crplan::inverseKinematics(robot, xyz);
    double worst = 0.0;
    bool within = true;
    for (std::size_t i = 0; i < shape.size(); ++i)
    {
        worst = std::max({worst, std::abs(back[i].s - shape[i].s), std::abs(back[i].kappa - shape[i].kappa),
                          std::abs(back[i].phi - shape[i].phi)});
        within = within && crplan::JonesLimits(robot.section(i)).contains(back[i]);
    }
    const bool ok = worst < 1e-9 && within;
    std::cout << "consumer_kinematics: IK(FK) error " << worst << ", within limits " << within
              << (ok ? " (ok)" : " (WRONG)") << "\n";
    return ok ? 0 : 1;
}
