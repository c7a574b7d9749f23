#include "crplan/core/ConfigurationDistances.hpp"

#include "crplan/core/JonesLimits.hpp"

#include <cmath>

namespace crplan
{
    double endpointDistanceSum(const Eigen::Vector3d *a, const Eigen::Vector3d *b, std::size_t n)
    {
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            sum += (a[i] - b[i]).norm();
        return sum;
    }

    double workspaceStep(const Robot &robot, const Shape &a, const Shape &b)
    {
        const Points pa = forwardKinematics(robot, a), pb = forwardKinematics(robot, b);
        double squared = 0.0;
        for (std::size_t i = 0; i < pa.size(); ++i)
            squared += (pb[i] - pa[i]).squaredNorm();
        return std::sqrt(squared);
    }

    double actuatorStep(const Robot &robot, const Shape &a, const Shape &b)
    {
        robot.expectOnePerSection(a.size(), "actuatorStep: first configuration's shapes");
        robot.expectOnePerSection(b.size(), "actuatorStep: second configuration's shapes");
        double change = 0.0;
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            const JonesLimits limits(robot.section(i));
            const auto la = limits.actuatorLengths(a[i]), lb = limits.actuatorLengths(b[i]);
            for (std::size_t j = 0; j < la.size(); ++j)
                change += std::abs(lb[j] - la[j]);
        }
        return change;
    }
} // namespace crplan
