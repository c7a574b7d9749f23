#pragma once
// Obstacles built in code for tests: primitives, cube meshes, voxel maps and the thesis pipe; and
// octrees compared voxel by voxel.
#include "Meshes.hpp"

#include "crplan/core/Robot.hpp"
#include "crplan/scene/Scene.hpp"

#include <octomap/OcTree.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace crplan::test
{
    /// A cylinder along `axis` (normalised here); infinite unless given a length.
    inline Obstacle cylinder(const Eigen::Vector3d &center, const Eigen::Vector3d &axis, double radius,
                             double length = std::numeric_limits<double>::infinity())
    {
        Obstacle o;
        o.type = Obstacle::Type::Cylinder;
        o.name = "cylinder";
        o.center = center;
        o.axis = axis.normalized();
        o.radius = radius;
        o.length = length;
        return o;
    }

    /// The thesis pipe (docs/experiment.md): infinite, along x through (0, −30, 80), radius 8.5.
    inline Obstacle pipe()
    {
        Obstacle o = cylinder({0, -30, 80}, Eigen::Vector3d::UnitX(), 8.5);
        o.name = "pipe";
        return o;
    }

    inline Obstacle sphere(const Eigen::Vector3d &center, double radius)
    {
        Obstacle o;
        o.type = Obstacle::Type::Sphere;
        o.name = "sphere";
        o.center = center;
        o.radius = radius;
        return o;
    }

    /// A box of edge lengths `size` centred at `center`, turned by roll, pitch, yaw as a scene's `rpy`.
    inline Obstacle box(const Eigen::Vector3d &center, const Eigen::Vector3d &size, const Eigen::Vector3d &rpy)
    {
        Obstacle o;
        o.type = Obstacle::Type::Box;
        o.name = "box";
        o.center = center;
        o.size = size;
        o.pose = BasePose{center, rpy}.transform();
        return o;
    }

    /// The same, turned about z only.
    inline Obstacle box(const Eigen::Vector3d &center, const Eigen::Vector3d &size, double yaw)
    {
        return box(center, size, Eigen::Vector3d(0.0, 0.0, yaw));
    }

    inline Obstacle capsule(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius)
    {
        Obstacle o;
        o.type = Obstacle::Type::Capsule;
        o.name = "capsule";
        o.a = a;
        o.b = b;
        o.radius = radius;
        return o;
    }

    /// unitCube() with edge `edge` as a closed mesh, placed by `pose` after scaling by `scale`: a
    /// solid, as the scene loader makes a closed mesh by default.
    inline Obstacle cubeMesh(double edge, const Eigen::Isometry3d &pose, double scale)
    {
        auto mesh = std::make_shared<TriangleMesh>(unitCube());
        for (Eigen::Vector3d &v : mesh->vertices)
            v *= edge;
        Obstacle o;
        o.type = Obstacle::Type::Mesh;
        o.name = "cube mesh";
        o.mesh = mesh;
        o.solid = true;
        o.pose = pose;
        o.scale = scale;
        return o;
    }

    /// An axis-aligned cube mesh of edge `edge` centred at `center`.
    inline Obstacle cubeMesh(const Eigen::Vector3d &center, double edge)
    {
        return cubeMesh(1.0, Eigen::Isometry3d(Eigen::Translation3d(center)), edge);
    }

    inline Obstacle octomapObstacle(std::shared_ptr<const octomap::OcTree> tree, double scale = 1.0,
                                    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity())
    {
        Obstacle o;
        o.type = Obstacle::Type::Octomap;
        o.name = "octomap";
        o.octree = std::move(tree);
        o.scale = scale;
        o.pose = pose;
        return o;
    }

    /// Marks occupied every voxel of `tree` whose centre (map coordinates) is `inside`,
    /// over the map box [lo, hi].
    inline void voxelise(octomap::OcTree &tree, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi,
                         const std::function<bool(const Eigen::Vector3d &)> &inside)
    {
        const octomap::OcTreeKey a = tree.coordToKey(lo.x(), lo.y(), lo.z());
        const octomap::OcTreeKey b = tree.coordToKey(hi.x(), hi.y(), hi.z());
        for (unsigned x = a[0]; x <= b[0]; ++x)
            for (unsigned y = a[1]; y <= b[1]; ++y)
                for (unsigned z = a[2]; z <= b[2]; ++z)
                {
                    const octomap::OcTreeKey key(x, y, z);
                    const Eigen::Vector3d c(tree.keyToCoord(key[0]), tree.keyToCoord(key[1]), tree.keyToCoord(key[2]));
                    if (inside(c))
                        tree.updateNode(key, true);
                }
    }

    /// A solid box of voxels: map coordinates (metres, 5 cm voxels) [0.15, 0.25] × [−0.05, 0.05] ×
    /// [0.45, 0.55], i.e. at scale 100 the 10 cm cube centred at (20, 0, 50) cm.
    inline std::shared_ptr<octomap::OcTree> voxelCube()
    {
        auto tree = std::make_shared<octomap::OcTree>(0.05);
        voxelise(*tree, {0.15, -0.05, 0.45}, {0.25, 0.05, 0.55},
                 [](const Eigen::Vector3d &c) {
                     return std::abs(c.x() - 0.2) < 0.05 && std::abs(c.y()) < 0.05 && std::abs(c.z() - 0.5) < 0.05;
                 });
        return tree;
    }

    /// Occupied leaves as (key, depth), sorted: pruning is canonical for equal occupancies, so
    /// equal lists mean equal occupied sets, without expanding large trees.
    inline std::vector<std::array<unsigned, 4>> occupiedLeaves(const octomap::OcTree &tree)
    {
        std::vector<std::array<unsigned, 4>> leaves;
        for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
            if (tree.isNodeOccupied(*it))
                leaves.push_back({it.getKey()[0], it.getKey()[1], it.getKey()[2], it.getDepth()});
        std::sort(leaves.begin(), leaves.end());
        return leaves;
    }
} // namespace crplan::test
