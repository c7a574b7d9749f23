#include "crplan/scene/ObstacleGeometry.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/scene/detail/MeshLoader.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace crplan
{
    namespace
    {
        [[noreturn]] void reject(const Obstacle &o, const std::string &what)
        {
            throw InputError("obstacle '" + describeObstacle(o) + "': " + what);
        }

        void requireFinite(const Obstacle &o, const char *field, const Eigen::Vector3d &v)
        {
            if (!v.allFinite())
            {
                std::ostringstream msg;
                msg << field << " = (" << v.transpose() << ") must be finite";
                reject(o, msg.str());
            }
        }

        void requirePositive(const Obstacle &o, const char *field, double value)
        {
            if (!std::isfinite(value) || value <= 0.0)
                reject(o, std::string(field) + " = " + std::to_string(value) + " must be a finite number > 0");
        }

        void validateMesh(const Obstacle &o)
        {
            if (!o.mesh || o.mesh->triangles.empty())
                reject(o, "mesh has no triangles (file '" + o.file + "')");
            const auto vertexCount = int(o.mesh->vertices.size());
            for (const auto &v : o.mesh->vertices)
                requireFinite(o, "mesh vertex", v);
            for (const auto &t : o.mesh->triangles)
                if (t.minCoeff() < 0 || t.maxCoeff() >= vertexCount)
                    reject(o, "triangle (" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                                  std::to_string(t[2]) + ") indexes beyond the " + std::to_string(vertexCount) +
                                  " vertices");
            // Checked afresh, not read from `closed`: hand-made meshes reach here too.
            if (const std::string defect = o.solid ? detail::closedSurfaceDefect(*o.mesh) : ""; !defect.empty())
                reject(o, "a solid mesh must be closed (file '" + o.file + "'): its " + defect);
        }

        Eigen::Isometry3d frameAt(const Eigen::Vector3d &origin, const Eigen::Vector3d &zAxis)
        {
            Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
            frame.translation() = origin;
            if (!zAxis.isZero(0.0)) // a capsule with a == b is a sphere: any orientation
                frame.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), zAxis).toRotationMatrix();
            return frame;
        }

        Eigen::AlignedBox3d aroundPoints(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius)
        {
            const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
            return {a.cwiseMin(b) - r, a.cwiseMax(b) + r};
        }
    } // namespace

    std::string describeObstacle(const Obstacle &obstacle)
    {
        return obstacle.name.empty() ? toString(obstacle.type) : obstacle.name;
    }

    void validateObstacle(const Obstacle &o)
    {
        requireFinite(o, "pose translation", o.pose.translation());
        if (!o.pose.linear().allFinite() || !o.pose.linear().isUnitary(1e-9))
            reject(o, "pose rotation must be a finite rotation matrix");
        switch (o.type)
        {
        case Obstacle::Type::Cylinder:
            requireFinite(o, "center", o.center);
            requireFinite(o, "axis", o.axis);
            if (std::abs(o.axis.norm() - 1.0) > 1e-9)
                reject(o, "axis must be a unit vector");
            requirePositive(o, "radius", o.radius);
            if (!(o.length > 0.0))
                reject(o, "length = " + std::to_string(o.length) + " must be > 0 (or +inf)");
            break;
        case Obstacle::Type::Box:
            requireFinite(o, "center", o.center);
            for (int i = 0; i < 3; ++i)
                requirePositive(o, "size", o.size[i]);
            break;
        case Obstacle::Type::Sphere:
            requireFinite(o, "center", o.center);
            requirePositive(o, "radius", o.radius);
            break;
        case Obstacle::Type::Capsule:
            requireFinite(o, "a", o.a);
            requireFinite(o, "b", o.b);
            requirePositive(o, "radius", o.radius);
            break;
        case Obstacle::Type::Mesh:
            requirePositive(o, "scale", o.scale);
            validateMesh(o);
            break;
        case Obstacle::Type::Octomap:
            requirePositive(o, "scale", o.scale);
            if (!o.octree)
                reject(o, "octree not loaded (file '" + o.file + "')");
            break;
        }
        if (!hasRepresentableExtent(o))
            reject(o, "its extent overflows (coordinates and sizes up to about 1e150 cm are representable)");
    }

    bool hasRepresentableExtent(const Obstacle &o)
    {
        const auto squares = [](const Eigen::Vector3d &v) { return std::isfinite(v.squaredNorm()); };
        if (o.type == Obstacle::Type::Cylinder && !std::isfinite(o.length))
            return squares(o.center) && squares(Eigen::Vector3d::Constant(2.0 * o.radius));
        const Eigen::AlignedBox3d box = obstacleBounds(o);
        return box.isEmpty() || (squares(box.min()) && squares(box.max()) && squares(box.sizes()));
    }

    Eigen::Isometry3d obstacleFrame(const Obstacle &o)
    {
        switch (o.type)
        {
        case Obstacle::Type::Cylinder:
            return frameAt(o.center, o.axis);
        case Obstacle::Type::Box:
        {
            Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
            frame.linear() = o.pose.linear();
            frame.translation() = o.center;
            return frame;
        }
        case Obstacle::Type::Sphere:
            return Eigen::Isometry3d(Eigen::Translation3d(o.center));
        case Obstacle::Type::Capsule:
            return frameAt(0.5 * (o.a + o.b), o.b - o.a);
        case Obstacle::Type::Mesh:
        case Obstacle::Type::Octomap:
            return o.pose;
        }
        return Eigen::Isometry3d::Identity();
    }

    Eigen::AlignedBox3d transformedBox(const Eigen::AlignedBox3d &local, const Eigen::Isometry3d &frame)
    {
        if (local.isEmpty())
            return local;
        const Eigen::Vector3d center = frame * local.center();
        const Eigen::Vector3d half = frame.linear().cwiseAbs() * (0.5 * local.sizes());
        return {center - half, center + half};
    }

    double boxGap(const Eigen::AlignedBox3d &a, const Eigen::AlignedBox3d &b)
    {
        return (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0).norm();
    }

    Eigen::AlignedBox3d obstacleBounds(const Obstacle &o)
    {
        switch (o.type)
        {
        case Obstacle::Type::Cylinder:
        {
            if (!std::isfinite(o.length))
            {
                const double inf = std::numeric_limits<double>::infinity();
                return {Eigen::Vector3d::Constant(-inf), Eigen::Vector3d::Constant(inf)};
            }
            // End discs of radius r about the axis: per world axis the disc spans r·sqrt(1 − axis_i²).
            const Eigen::Vector3d halfAxis = 0.5 * o.length * o.axis;
            const Eigen::Vector3d disc = (Eigen::Vector3d::Ones() - o.axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
            const Eigen::Vector3d half = halfAxis.cwiseAbs() + o.radius * disc;
            return {o.center - half, o.center + half};
        }
        case Obstacle::Type::Box:
            return transformedBox({-0.5 * o.size, 0.5 * o.size}, obstacleFrame(o));
        case Obstacle::Type::Sphere:
            return aroundPoints(o.center, o.center, o.radius);
        case Obstacle::Type::Capsule:
            return aroundPoints(o.a, o.b, o.radius);
        case Obstacle::Type::Mesh:
        {
            Eigen::AlignedBox3d box;
            if (o.mesh)
                for (const auto &v : o.mesh->vertices)
                    box.extend(o.pose * (o.scale * v));
            return box;
        }
        case Obstacle::Type::Octomap:
        {
            if (!o.octree || o.octree->size() == 0)
                return {};
            Eigen::Vector3d lo, hi;
            o.octree->getMetricMin(lo.x(), lo.y(), lo.z());
            o.octree->getMetricMax(hi.x(), hi.y(), hi.z());
            return transformedBox({o.scale * lo, o.scale * hi}, o.pose);
        }
        }
        return {};
    }
} // namespace crplan
