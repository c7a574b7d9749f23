#include "crplan/scene/Scene.hpp"

#include "crplan/scene/ObstacleGeometry.hpp"

namespace crplan
{
    const char *toString(Obstacle::Type type)
    {
        switch (type)
        {
        case Obstacle::Type::Cylinder:
            return "cylinder";
        case Obstacle::Type::Box:
            return "box";
        case Obstacle::Type::Sphere:
            return "sphere";
        case Obstacle::Type::Capsule:
            return "capsule";
        case Obstacle::Type::Mesh:
            return "mesh";
        case Obstacle::Type::Octomap:
            return "octomap";
        }
        return "unknown";
    }

    Eigen::AlignedBox3d Obstacle::bounds() const
    {
        return isInfinite() ? Eigen::AlignedBox3d() : obstacleBounds(*this);
    }

    Eigen::AlignedBox3d Scene::bounds() const
    {
        // Everything the arm can reach from its base, plus every finite obstacle.
        const Eigen::Vector3d base = robot.base().translation();
        const Eigen::Vector3d reach = Eigen::Vector3d::Constant(robot.reach());
        Eigen::AlignedBox3d box(base - reach, base + reach);
        for (const Obstacle &obstacle : obstacles)
            if (!obstacle.isInfinite())
                box.extend(obstacle.bounds());
        return box;
    }
}  // namespace crplan
