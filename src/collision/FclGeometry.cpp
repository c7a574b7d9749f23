#include "crplan/collision/detail/FclGeometry.hpp"

#include "crplan/scene/ObstacleGeometry.hpp"
#include "crplan/collision/detail/OctreeGeometry.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

namespace crplan
{
    namespace
    {
        using Object = std::unique_ptr<fcl::CollisionObjectd>;

        Object posed(std::shared_ptr<fcl::CollisionGeometryd> geometry, const Eigen::Isometry3d &frame)
        {
            return std::make_unique<fcl::CollisionObjectd>(std::move(geometry), fcl::Transform3d(frame.matrix()));
        }

        Object cylinder(const Obstacle &o, const Eigen::AlignedBox3d &clip)
        {
            if (std::isfinite(o.length))
                return posed(std::make_shared<fcl::Cylinderd>(o.radius, o.length), obstacleFrame(o));
            // Every point of the box lies within its half-diagonal of the axis point nearest to the
            // box centre: a piece of that half-length each way covers the box.
            const Eigen::Vector3d c = clip.center();
            const double half = 0.5 * clip.diagonal().norm();
            Obstacle piece = o;
            piece.center = o.center + (c - o.center).dot(o.axis) * o.axis;
            piece.length = 2.0 * half;
            return posed(std::make_shared<fcl::Cylinderd>(o.radius, piece.length), obstacleFrame(piece));
        }

        Object mesh(const Obstacle &o)
        {
            std::vector<fcl::Vector3d> vertices;
            vertices.reserve(o.mesh->vertices.size());
            for (const auto &v : o.mesh->vertices)
                vertices.push_back(o.scale * v);
            std::vector<fcl::Triangle> triangles;
            triangles.reserve(o.mesh->triangles.size());
            for (const auto &t : o.mesh->triangles)
                triangles.emplace_back(t[0], t[1], t[2]);
            auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            model->beginModel(int(triangles.size()), int(vertices.size()));
            model->addSubModel(vertices, triangles);
            model->endModel();
            return posed(std::move(model), o.pose);
        }

        Object octree(const Obstacle &o)
        {
            std::shared_ptr<const octomap::OcTree> scaled = detail::scaledOctree(*o.octree, o.scale);
            const Eigen::AlignedBox3d content = detail::occupiedBounds(*scaled);
            if (content.isEmpty())
                return nullptr; // nothing to hit (and FCL's distance would walk a null root)
            auto geometry = std::make_shared<fcl::OcTreed>(scaled);
            Object object = posed(geometry, o.pose);
            // fcl::OcTree sizes its box from the tree depth (2^16 voxels wide): use the content.
            geometry->aabb_local = fcl::AABBd(content.min(), content.max());
            geometry->aabb_center = content.center();
            geometry->aabb_radius = 0.5 * content.diagonal().norm();
            object->computeAABB();
            return object;
        }

        Eigen::AlignedBox3d box(const fcl::CollisionObjectd &o)
        {
            return {o.getAABB().min_, o.getAABB().max_};
        }
    } // namespace

    std::unique_ptr<fcl::CollisionObjectd> detail::fclObject(const Obstacle &o, const Eigen::AlignedBox3d &clip)
    {
        switch (o.type)
        {
        case Obstacle::Type::Cylinder:
            return cylinder(o, clip);
        case Obstacle::Type::Box:
            return posed(std::make_shared<fcl::Boxd>(o.size), obstacleFrame(o));
        case Obstacle::Type::Sphere:
            return posed(std::make_shared<fcl::Sphered>(o.radius), obstacleFrame(o));
        case Obstacle::Type::Capsule:
            return posed(std::make_shared<fcl::Capsuled>(o.radius, (o.b - o.a).norm()), obstacleFrame(o));
        case Obstacle::Type::Mesh:
            return mesh(o);
        case Obstacle::Type::Octomap:
            return octree(o);
        }
        return nullptr;
    }

    bool detail::fclCollide(const fcl::CollisionObjectd &a, const fcl::CollisionObjectd &b)
    {
        fcl::CollisionRequestd request;
        request.gjk_solver_type = fcl::GST_LIBCCD;
        fcl::CollisionResultd result;
        fcl::collide(&a, &b, request, result);
        return result.isCollision();
    }

    double detail::fclDistance(const fcl::CollisionObjectd &a, const fcl::CollisionObjectd &b, double relativeError)
    {
        // Unsigned distance with libccd: GST_INDEP's signed variant aborts on penetrating capsules.
        fcl::DistanceRequestd request;
        request.rel_err = relativeError;
        request.gjk_solver_type = fcl::GST_LIBCCD;
        request.distance_tolerance = 1e-10; // at FCL's 1e-6, box–capsule distances strayed by 1e-3 cm
        fcl::DistanceResultd result;
        try
        {
            fcl::distance(&a, &b, request, result);
        }
        catch (const std::exception &)
        {
            return boxGap(box(a), box(b));
        }
        return std::max(0.0, result.min_distance);
    }
} // namespace crplan
