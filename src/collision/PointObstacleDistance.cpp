#include "crplan/collision/PointObstacleDistance.hpp"

#include "crplan/collision/detail/MeshWinding.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crplan
{
    namespace
    {
        double segmentDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
        {
            const Eigen::Vector3d ab = b - a;
            const double length2 = ab.squaredNorm();
            // a == b is a sphere: the projection parameter is then 0.
            const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
            return (p - (a + t * ab)).norm();
        }

        /// Signed distance of a 2-D "box" with per-axis excess `excess` (negative inside).
        template <int N> double boxSignedDistance(const Eigen::Matrix<double, N, 1> &excess)
        {
            return excess.cwiseMax(0.0).norm() + std::min(excess.maxCoeff(), 0.0);
        }

        double cylinderDistance(const Obstacle &c, const Eigen::Vector3d &p)
        {
            const Eigen::Vector3d rel = p - c.center;
            const double along = rel.dot(c.axis);
            const double radial = (rel - along * c.axis).norm();
            if (c.isInfinite())
                return radial - c.radius;
            return boxSignedDistance<2>(Eigen::Vector2d(radial - c.radius, std::abs(along) - 0.5 * c.length));
        }

        double boxDistance(const Obstacle &box, const Eigen::Vector3d &p)
        {
            const Eigen::Vector3d local = box.pose.inverse() * p;
            return boxSignedDistance<3>(local.cwiseAbs() - 0.5 * box.size);
        }

        /// Closest point of triangle abc to p (Voronoi regions of the vertices, edges and face).
        Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                          const Eigen::Vector3d &c)
        {
            const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
            const double d1 = ab.dot(ap), d2 = ac.dot(ap);
            if (d1 <= 0.0 && d2 <= 0.0)
                return a;
            const Eigen::Vector3d bp = p - b;
            const double d3 = ab.dot(bp), d4 = ac.dot(bp);
            if (d3 >= 0.0 && d4 <= d3)
                return b;
            const Eigen::Vector3d cp = p - c;
            const double d5 = ab.dot(cp), d6 = ac.dot(cp);
            if (d6 >= 0.0 && d5 <= d6)
                return c;
            const double vc = d1 * d4 - d3 * d2;
            if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
                return a + d1 / (d1 - d3) * ab;
            const double vb = d5 * d2 - d1 * d6;
            if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
                return a + d2 / (d2 - d6) * ac;
            const double va = d3 * d6 - d5 * d4;
            if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
                return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
            const double denominator = va + vb + vc;
            if (!(denominator > 0.0))
                return a; // degenerate (zero-area) triangle: its vertex regions cover it
            return a + (vb / denominator) * ab + (vc / denominator) * ac;
        }

        double meshDistance(const Obstacle &obstacle, const Eigen::Vector3d &p)
        {
            const TriangleMesh &mesh = *obstacle.mesh;
            const Eigen::Vector3d local = obstacle.pose.inverse() * p / obstacle.scale;
            double nearest2 = std::numeric_limits<double>::infinity();
            for (const Eigen::Vector3i &t : mesh.triangles)
            {
                const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
                nearest2 = std::min(nearest2, (closestOnTriangle(local, a, b, c) - local).squaredNorm());
            }
            const double distance = obstacle.scale * std::sqrt(nearest2);
            // A surface mesh has no inside: its distance is never negative.
            return detail::insideSolidMesh(obstacle, p) ? -distance : distance;
        }

        /// Distance from p to the box spanned by the finest voxel centres of a leaf.
        double leafCentresDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &centre, double leafSize,
                                   double resolution)
        {
            const double halfSpan = 0.5 * (leafSize - resolution);
            const Eigen::Vector3d excess = ((p - centre).cwiseAbs().array() - halfSpan).max(0.0);
            return excess.norm();
        }

        bool octomapClear(const Obstacle &obstacle, const Eigen::Vector3d &point, double clearance)
        {
            const octomap::OcTree &tree = *obstacle.octree;
            const Eigen::Vector3d local = obstacle.pose.inverse() * point / obstacle.scale;
            const double resolution = tree.getResolution();
            const double reach = clearance / obstacle.scale + 0.5 * std::sqrt(3.0) * resolution;
            // The key space covers ±32768 voxels; clamp so that a query box reaching past it
            // still visits the voxels inside.
            const double limit = 32767.0 * resolution;
            const auto corner = [&](double sign)
            {
                const Eigen::Vector3d c = (local.array() + sign * reach).min(limit).max(-limit);
                return octomap::point3d(float(c.x()), float(c.y()), float(c.z()));
            };
            for (auto it = tree.begin_leafs_bbx(corner(-1.0), corner(1.0)); it != tree.end_leafs_bbx(); ++it)
            {
                if (!tree.isNodeOccupied(*it))
                    continue;
                const Eigen::Vector3d centre(it.getX(), it.getY(), it.getZ());
                if (leafCentresDistance(local, centre, it.getSize(), resolution) <= reach)
                    return false;
            }
            return true;
        }
    }  // namespace

    double signedDistance(const Obstacle &obstacle, const Eigen::Vector3d &point)
    {
        switch (obstacle.type)
        {
        case Obstacle::Type::Sphere:
            return (point - obstacle.center).norm() - obstacle.radius;
        case Obstacle::Type::Capsule:
            return segmentDistance(point, obstacle.a, obstacle.b) - obstacle.radius;
        case Obstacle::Type::Cylinder:
            return cylinderDistance(obstacle, point);
        case Obstacle::Type::Box:
            return boxDistance(obstacle, point);
        case Obstacle::Type::Mesh:
            return meshDistance(obstacle, point);
        case Obstacle::Type::Octomap:
            break;
        }
        throw std::invalid_argument("signedDistance: '" + obstacle.name + "' is an octomap (no exact surface)");
    }

    bool isClear(const Obstacle &obstacle, const Eigen::Vector3d &point, double clearance)
    {
        if (obstacle.type == Obstacle::Type::Octomap)
            return octomapClear(obstacle, point, clearance);
        return signedDistance(obstacle, point) > clearance;
    }
}  // namespace crplan
