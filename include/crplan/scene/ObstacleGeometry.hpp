#pragma once
// Where a scene obstacle sits: its local frame, its world bounding box, and the checks that make
// it usable as collision geometry. Conventions (the scene data model's fields):
// - cylinder: axis `axis` through `center`, local z along the axis; length +inf = infinite;
// - box: centred at `center`, edges `size` along the axes of pose.linear() (pose's translation unused);
// - sphere: `center`, `radius`; capsule: segment a–b, `radius`, local z from a to b;
// - mesh, octomap: world point = pose · (scale · local point).
#include "crplan/scene/Scene.hpp"

#include <Eigen/Geometry>

namespace crplan
{
    /// Throws InputError naming the obstacle when a field is non-finite, out of range or missing
    /// (non-positive sizes, zero axis, absent or empty mesh, index out of range, a solid mesh that
    /// is not closed, absent octree, an extent that hasRepresentableExtent refuses).
    void validateObstacle(const Obstacle &obstacle);

    /// True when the obstacle's world bounds (corners and sizes) can be squared without overflow,
    /// as every distance and the renderer's camera need: coordinates and sizes up to about 1e150 cm.
    /// An infinite cylinder is judged by its centre and diameter.
    bool hasRepresentableExtent(const Obstacle &obstacle);

    /// The obstacle's local frame (see the conventions above); for meshes and octomaps `pose`,
    /// the scale being applied before it.
    Eigen::Isometry3d obstacleFrame(const Obstacle &obstacle);

    /// World axis-aligned bounds; unbounded (±inf) for an infinite cylinder; empty for an octomap
    /// without nodes. Octomaps use their metric bounds (every known voxel).
    Eigen::AlignedBox3d obstacleBounds(const Obstacle &obstacle);

    /// World bounds of a local axis-aligned box under `frame`.
    Eigen::AlignedBox3d transformedBox(const Eigen::AlignedBox3d &local, const Eigen::Isometry3d &frame);

    /// Smallest distance between two boxes (0 when they overlap).
    double boxGap(const Eigen::AlignedBox3d &a, const Eigen::AlignedBox3d &b);

    /// Display name for messages: the obstacle's name, else its type.
    std::string describeObstacle(const Obstacle &obstacle);
} // namespace crplan
