#include "crplan/collision/detail/MeshWinding.hpp"

#include <cmath>

namespace crplan
{
    namespace
    {
        /// Signed solid angle of triangle abc seen from the origin (Van Oosterom–Strackee).
        double solidAngle(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c)
        {
            const double la = a.norm(), lb = b.norm(), lc = c.norm();
            const double numerator = a.dot(b.cross(c));
            const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
            return 2.0 * std::atan2(numerator, denominator);
        }
    } // namespace

    double detail::windingNumber(const TriangleMesh &mesh, const Eigen::Vector3d &local)
    {
        double angle = 0.0;
        for (const Eigen::Vector3i &t : mesh.triangles)
            angle += solidAngle(mesh.vertices[t[0]] - local, mesh.vertices[t[1]] - local, mesh.vertices[t[2]] - local);
        return angle / (4.0 * M_PI);
    }

    bool detail::insideSolidMesh(const Obstacle &obstacle, const Eigen::Vector3d &point)
    {
        if (obstacle.type != Obstacle::Type::Mesh || !obstacle.solid)
            return false;
        const Eigen::Vector3d local = obstacle.pose.inverse() * point / obstacle.scale;
        return std::abs(detail::windingNumber(*obstacle.mesh, local)) >= 0.5;
    }
} // namespace crplan
