#pragma once
// A planning problem as read from a scene file (format: environments/README.md): robot on its base,
// motion mode, obstacles, start, ordered waypoints and goal with its tolerance, and the safety margin.
#include "crplan/core/ActuatorInterpolation.hpp"
#include "crplan/core/Robot.hpp"
#include "crplan/core/Kinematics.hpp"
#include "crplan/core/MotionMode.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace octomap
{
    class OcTree;
}

namespace crplan
{
    /// A triangle mesh in its own frame (as read from the file, before pose and scale).
    struct TriangleMesh
    {
        std::vector<Eigen::Vector3d> vertices;
        std::vector<Eigen::Vector3i> triangles;
        /// Bounds a volume: every edge borders exactly two triangles that run it in opposite
        /// directions (closedSurfaceDefect, scene/detail/MeshLoader.hpp; environments/README.md).
        bool closed{false};
    };

    /// One obstacle, in world coordinates (cm). Plain data; collision geometry is built from it.
    /// Placement per type: cylinder (center, unit axis, radius, length), box (pose: translation =
    /// center, rotation from `rpy`; size), sphere (center, radius), capsule (segment a–b, radius),
    /// mesh and octomap (a local point q is at pose · (scale · q) in the world).
    struct Obstacle
    {
        enum class Type
        {
            Cylinder,
            Box,
            Sphere,
            Capsule,
            Mesh,
            Octomap
        };

        Type type{Type::Sphere};
        std::string name;                 ///< from `name:`, else "obstacles[i]"
        Eigen::Vector3d center{Eigen::Vector3d::Zero()};  ///< cylinder, box, sphere
        Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};   ///< cylinder (unit)
        double radius{0.0};               ///< cylinder, sphere, capsule
        double length{std::numeric_limits<double>::infinity()};  ///< cylinder; +inf = infinite
        Eigen::Vector3d size{Eigen::Vector3d::Zero()};    ///< box edge lengths
        Eigen::Vector3d a{Eigen::Vector3d::Zero()}, b{Eigen::Vector3d::Zero()};  ///< capsule ends
        Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};  ///< box (rpy), mesh, octomap
        double scale{1.0};                ///< mesh, octomap (e.g. 100: metres → cm)
        std::string file;                 ///< mesh, octomap: absolute path
        std::shared_ptr<const TriangleMesh> mesh;      ///< mesh: loaded at scene load
        /// mesh: a solid (its inside is an obstacle too, as for a box) rather than a surface; only
        /// a closed mesh can be one (scene key `solid`, default: closed ⇒ solid).
        bool solid{false};
        std::shared_ptr<const octomap::OcTree> octree; ///< octomap: loaded at scene load, non-empty

        bool isInfinite() const { return type == Type::Cylinder && !std::isfinite(length); }

        /// World axis-aligned bounding box; empty for an infinite cylinder. An octomap's box is
        /// its metric bounds (every known voxel), transformed and scaled.
        Eigen::AlignedBox3d bounds() const;
    };

    /// The scene-file spelling of a type ("cylinder", "box", …).
    const char *toString(Obstacle::Type type);

    /// A configuration as the scene gives it, resolved to both forms.
    struct SceneConfiguration
    {
        Shape shape;
        Points xyz;  ///< world end-points
    };

    struct Scene
    {
        std::string path;  ///< the scene file
        Robot robot;
        MotionMode motionMode{MotionMode::Spatial};
        std::vector<Obstacle> obstacles;
        SceneConfiguration start;
        std::vector<SceneConfiguration> waypoints;
        SceneConfiguration goal;
        double goalTolerance{15.0};  ///< sum over sections of end-point distances (docs/planners.md)
        /// cm: a configuration is valid only if its clearance exceeds it (docs/kinematics.md §3); 0 is
        /// the thesis' own definition, where any clearance > 0 will do.
        double safetyMargin{0.0};
        /// The motion model (docs/motion-model.md): how the arm moves between two shapes, for the
        /// planners' motions, path re-validation, trajectories, teleoperation and the viewer alike.
        /// Every actuator length linear (the default: what the hardware executes, within the Jones
        /// limits) or the bending vector linear.
        ShapeInterpolation interpolation{ShapeInterpolation::ActuatorLengths};

        /// Axis-aligned box holding the robot's reach around its base (a cube of half-width
        /// Robot::reach()) and every finite obstacle's bounds(); consumers clip infinite
        /// cylinders to it.
        Eigen::AlignedBox3d bounds() const;
    };
}  // namespace crplan
