#include "crplan/Scene.hpp"

#include "crplan/ObstacleGeometry.hpp"

#include <cmath>

namespace crplan
{
    Eigen::AlignedBox3d Scene::bounds() const
    {
        // Everything the arm can reach from its base, plus every finite obstacle.
        const Eigen::Vector3d base = robot.base().translation();
        const Eigen::Vector3d reach = Eigen::Vector3d::Constant(robot.reach());
        Eigen::AlignedBox3d box(base - reach, base + reach);
        for (const auto &obstacle : obstacles)
        {
            const Eigen::AlignedBox3d b = obstacleBounds(obstacle);
            if (!b.isEmpty() && b.min().allFinite() && b.max().allFinite())
                box.extend(b);
        }
        return box;
    }
} // namespace crplan
