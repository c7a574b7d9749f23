#pragma once
// FCL collision objects for scene obstacles (world pose included): cylinders (infinite ones
// clipped to a given box), boxes, spheres, capsules, meshes as fcl::BVHModel<OBBRSS> surfaces
// (FclObstacles adds a solid mesh's inside),
// octomaps as fcl::OcTree (scaled copy, world AABB from the occupied voxels rather than from
// the tree depth).
#include "crplan/scene/Scene.hpp"

#include <fcl/narrowphase/collision_object.h>

#include <memory>

namespace crplan::detail
{
    /// `obstacle` must be validated. `clip` bounds where an infinite cylinder matters: it becomes
    /// a finite one covering the whole box. Null for an octomap without occupied voxels.
    std::unique_ptr<fcl::CollisionObjectd> fclObject(const Obstacle &obstacle, const Eigen::AlignedBox3d &clip);

    /// FCL's own test of two objects (libccd GJK).
    bool fclCollide(const fcl::CollisionObjectd &a, const fcl::CollisionObjectd &b);

    /// FCL's distance of two objects, 0 on contact (libccd GJK, unsigned). Should FCL throw, the
    /// gap between their bounding boxes, a lower bound, stands in (never an over-estimate). With a
    /// `relativeError` r, a mesh's distance d may come out up to (1 + r)·d (FCL's rel_err).
    double fclDistance(const fcl::CollisionObjectd &a, const fcl::CollisionObjectd &b, double relativeError = 0.0);
} // namespace crplan::detail
