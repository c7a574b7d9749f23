#include "crplan/Scene.hpp"

#include <octomap/OcTree.h>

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

    namespace
    {
        Eigen::AlignedBox3d around(const Eigen::Vector3d &center, const Eigen::Vector3d &halfExtent)
        {
            return {center - halfExtent, center + halfExtent};
        }

        /// Box of the eight corners of `local` mapped by `transform`.
        Eigen::AlignedBox3d transformed(const Eigen::AlignedBox3d &local, const Eigen::Isometry3d &transform,
                                        double scale)
        {
            Eigen::AlignedBox3d out;
            for (int c = 0; c < 8; ++c)
                out.extend(transform * (scale * local.corner(Eigen::AlignedBox3d::CornerType(c))));
            return out;
        }

        Eigen::AlignedBox3d octreeBounds(const octomap::OcTree &tree)
        {
            double x0, y0, z0, x1, y1, z1;
            tree.getMetricMin(x0, y0, z0);
            tree.getMetricMax(x1, y1, z1);
            return {Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1)};
        }
    } // namespace

    Eigen::AlignedBox3d Obstacle::bounds() const
    {
        switch (type)
        {
        case Type::Sphere:
            return around(center, Eigen::Vector3d::Constant(radius));
        case Type::Capsule:
            return {a.cwiseMin(b) - Eigen::Vector3d::Constant(radius),
                    a.cwiseMax(b) + Eigen::Vector3d::Constant(radius)};
        case Type::Cylinder:
        {
            if (isInfinite())
                return {};
            // Exact box of a disc-capped cylinder: along each world axis the axis segment
            // contributes |a_i|·L/2 and the rim disc r·sqrt(1 − a_i²).
            const Eigen::Vector3d rim = (Eigen::Vector3d::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
            return around(center, 0.5 * length * axis.cwiseAbs() + radius * rim);
        }
        case Type::Box:
            return around(pose.translation(), 0.5 * pose.rotation().cwiseAbs() * size);
        case Type::Mesh:
        {
            Eigen::AlignedBox3d out;
            for (const Eigen::Vector3d &v : mesh->vertices)
                out.extend(pose * (scale * v));
            return out;
        }
        case Type::Octomap:
            return transformed(octreeBounds(*octree), pose, scale);
        }
        return {};
    }

    Eigen::AlignedBox3d Scene::bounds() const
    {
        Eigen::AlignedBox3d box = around(robot.base().translation(), Eigen::Vector3d::Constant(robot.reach()));
        for (const Obstacle &obstacle : obstacles)
            if (!obstacle.isInfinite())
                box.extend(obstacle.bounds());
        return box;
    }
} // namespace crplan
