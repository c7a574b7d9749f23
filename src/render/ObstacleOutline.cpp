#include "crplan/render/detail/ObstacleOutline.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/scene/ObstacleGeometry.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_point.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

namespace crplan
{
    namespace
    {
        namespace bg = boost::geometry;
        using HullPoint = bg::model::d2::point_xy<double>;

        constexpr int circleSamples = 96;

        detail::Outline convexHull(const std::vector<Eigen::Vector2d> &points)
        {
            bg::model::multi_point<HullPoint> cloud;
            for (const auto &p : points)
                cloud.emplace_back(p.x(), p.y());
            bg::model::polygon<HullPoint> hull;
            bg::convex_hull(cloud, hull);
            detail::Outline out;
            for (const auto &p : hull.outer())
                out.emplace_back(p.x(), p.y());
            return out;
        }

        /// A circle of `radius` cm about a world point, drawn in the picture plane (a sphere's
        /// orthographic outline).
        void addPictureCircle(std::vector<Eigen::Vector2d> &points, const SceneProjection &projection,
                              const Eigen::Vector3d &center, double radius)
        {
            const Eigen::Vector2d c = projection.toPixel(center);
            const double r = radius * projection.pixelsPerCm();
            for (int i = 0; i < circleSamples; ++i)
            {
                const double a = 2 * M_PI * i / circleSamples;
                points.push_back(c + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
            }
        }

        /// The end discs of a cylinder of `length` along the local z of `frame`.
        void addCylinderRims(std::vector<Eigen::Vector2d> &points, const SceneProjection &projection,
                             const Eigen::Isometry3d &frame, double radius, double length)
        {
            for (double z : {-0.5 * length, 0.5 * length})
                for (int i = 0; i < circleSamples; ++i)
                {
                    const double a = 2 * M_PI * i / circleSamples;
                    points.push_back(projection.toPixel(frame * Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), z)));
                }
        }

        /// The part of the line center + t·axis inside `box` as [t0, t1] (slab method); false if none.
        bool clipLine(const Eigen::Vector3d &center, const Eigen::Vector3d &axis, const Eigen::AlignedBox3d &box,
                      double &t0, double &t1)
        {
            t0 = -INFINITY;
            t1 = INFINITY;
            for (int i = 0; i < 3; ++i)
            {
                if (std::abs(axis[i]) < 1e-12)
                {
                    if (center[i] < box.min()[i] || center[i] > box.max()[i])
                        return false;
                    continue;
                }
                const double a = (box.min()[i] - center[i]) / axis[i], b = (box.max()[i] - center[i]) / axis[i];
                t0 = std::max(t0, std::min(a, b));
                t1 = std::min(t1, std::max(a, b));
            }
            return t1 > t0;
        }

        /// Pixels [first, last) whose centres lie within `half` of `centre`, at least the one under it.
        std::pair<int, int> coveredPixels(double centre, double half)
        {
            const int first = int(std::ceil(centre - half - 0.5)), last = int(std::floor(centre + half - 0.5)) + 1;
            if (last > first)
                return {first, last};
            const int under = int(std::floor(centre));
            return {under, under + 1};
        }

        detail::Outline cylinderOutline(const Obstacle &o, const SceneProjection &projection, const Eigen::AlignedBox3d &clip)
        {
            Obstacle piece = o;
            if (o.isInfinite())
            {
                double t0 = 0, t1 = 0;
                if (!clipLine(o.center, o.axis, clip, t0, t1))
                    return {};
                piece.center = o.center + 0.5 * (t0 + t1) * o.axis;
                piece.length = t1 - t0;
            }
            std::vector<Eigen::Vector2d> points;
            addCylinderRims(points, projection, obstacleFrame(piece), piece.radius, piece.length);
            return convexHull(points);
        }
    } // namespace

    detail::Outline detail::primitiveOutline(const Obstacle &o, const SceneProjection &projection, const Eigen::AlignedBox3d &clip)
    {
        std::vector<Eigen::Vector2d> points;
        switch (o.type)
        {
        case Obstacle::Type::Cylinder:
            return cylinderOutline(o, projection, clip);
        case Obstacle::Type::Box:
        {
            const Eigen::Isometry3d frame = obstacleFrame(o);
            const Eigen::AlignedBox3d local(-0.5 * o.size, 0.5 * o.size);
            for (int i = 0; i < 8; ++i)
                points.push_back(projection.toPixel(frame * local.corner(Eigen::AlignedBox3d::CornerType(i))));
            break;
        }
        case Obstacle::Type::Sphere:
            addPictureCircle(points, projection, o.center, o.radius);
            break;
        case Obstacle::Type::Capsule:
            addPictureCircle(points, projection, o.a, o.radius);
            addPictureCircle(points, projection, o.b, o.radius);
            break;
        case Obstacle::Type::Mesh:
        case Obstacle::Type::Octomap:
            throw InputError(describeObstacle(o) + ": a " + toString(o.type) + " has no primitive outline");
        }
        return convexHull(points);
    }

    std::vector<detail::Outline> detail::meshTriangles(const Obstacle &o, const SceneProjection &projection)
    {
        std::vector<Eigen::Vector2d> vertices;
        vertices.reserve(o.mesh->vertices.size());
        for (const auto &v : o.mesh->vertices)
            vertices.push_back(projection.toPixel(o.pose * (o.scale * v)));
        std::vector<detail::Outline> triangles;
        triangles.reserve(o.mesh->triangles.size());
        for (const auto &t : o.mesh->triangles)
            triangles.push_back({vertices[std::size_t(t[0])], vertices[std::size_t(t[1])], vertices[std::size_t(t[2])]});
        return triangles;
    }

    std::vector<std::uint32_t> detail::voxelCoverage(const Obstacle &o, const SceneProjection &projection, int width,
                                             int height)
    {
        std::vector<std::uint32_t> counts(std::size_t(width) * std::size_t(height), 0);
        const octomap::OcTree &tree = *o.octree;
        // A leaf's cube of half-edge h covers, along a picture axis e, h · Σ_i |e · R_i| (R = pose rotation).
        const Eigen::Matrix3d rotation = o.pose.linear();
        const double spreadRight = (projection.right().transpose() * rotation).cwiseAbs().sum();
        const double spreadUp = (projection.up().transpose() * rotation).cwiseAbs().sum();
        const double pixelsPerCm = projection.pixelsPerCm();
        for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
        {
            if (!tree.isNodeOccupied(*it))
                continue;
            const octomap::point3d c = it.getCoordinate();
            const Eigen::Vector2d p = projection.toPixel(o.pose * (o.scale * Eigen::Vector3d(c.x(), c.y(), c.z())));
            const double half = 0.5 * o.scale * it.getSize() * pixelsPerCm;
            const auto [x0, x1] = coveredPixels(p.x(), half * spreadRight);
            const auto [y0, y1] = coveredPixels(p.y(), half * spreadUp);
            for (int y = std::max(y0, 0); y < std::min(y1, height); ++y)
                for (int x = std::max(x0, 0); x < std::min(x1, width); ++x)
                    ++counts[std::size_t(y) * std::size_t(width) + std::size_t(x)];
        }
        return counts;
    }
} // namespace crplan
