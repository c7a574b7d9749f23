#include "crplan/scene/SceneLoader.hpp"

#include "crplan/core/BendingVector.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/scene/ObstacleGeometry.hpp"
#include "crplan/scene/detail/MeshLoader.hpp"
#include "crplan/scene/OctomapLoader.hpp"
#include "crplan/scene/RobotLoader.hpp"
#include "crplan/scene/detail/RobotParser.hpp"
#include "crplan/io/YamlFields.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace crplan
{
    namespace
    {
        namespace fs = std::filesystem;

        /// |x| in the base frame up to which a planar_yz end-point counts as planar (cm); the
        /// thesis' own on-axis threshold (docs/kinematics.md §4), loose enough for φ typed as 1.5707963.
        constexpr double planarTolerance = 1e-4;

        Robot readRobot(const yaml::Field &field, const fs::path &directory)
        {
            if (field.node.IsMap())
                return detail::parseRobot(field);
            if (!field.node.IsScalar())
                field.fail("expected a robot file path or an inline robot mapping");
            return loadRobot(field.toExistingFile(directory));
        }

        Eigen::Vector3d readRpy(const yaml::Field &parent)
        {
            return parent.has("rpy") ? parent.child("rpy").toVector3() : Eigen::Vector3d::Zero();
        }

        /// An optional `position` and `rpy` (base, mesh, octomap).
        BasePose readPlacement(const yaml::Field &parent)
        {
            const Eigen::Vector3d position =
                parent.has("position") ? parent.child("position").toVector3() : Eigen::Vector3d::Zero();
            return {position, readRpy(parent)};
        }

        MotionMode readMotion(const yaml::Field &field)
        {
            const std::string name = field.toString();
            if (name == "spatial")
                return MotionMode::Spatial;
            if (name == "planar_yz")
                return MotionMode::PlanarYZ;
            field.fail("unknown motion (expected spatial or planar_yz)");
        }

        ShapeInterpolation readInterpolation(const yaml::Field &field)
        {
            try
            {
                return parseShapeInterpolation(field.toString(), "interpolation");
            }
            catch (const InputError &)
            {
                field.fail("unknown interpolation (expected bending or actuator)");
            }
        }

        Obstacle::Type readType(const yaml::Field &field)
        {
            const std::string name = field.toString();
            for (const auto type : {Obstacle::Type::Cylinder, Obstacle::Type::Box, Obstacle::Type::Sphere,
                                    Obstacle::Type::Capsule, Obstacle::Type::Mesh, Obstacle::Type::Octomap})
                if (name == toString(type))
                    return type;
            field.fail("unknown obstacle type (expected cylinder, box, sphere, capsule, mesh or octomap)");
        }

        Eigen::Vector3d readPositiveSize(const yaml::Field &field)
        {
            field.toVector3(); // shape and finiteness first, then each edge
            return {field.item(0).toPositive(), field.item(1).toPositive(), field.item(2).toPositive()};
        }

        Eigen::Vector3d readUnitAxis(const yaml::Field &field)
        {
            const Eigen::Vector3d axis = field.toVector3();
            if (!std::isfinite(axis.squaredNorm()))
                field.fail("axis's length overflows (give a direction of moderate size, e.g. [1, 0, 0])");
            if (!(axis.norm() > 1e-12))
                field.fail("axis must be non-zero");
            return axis.normalized();
        }

        double readLength(const yaml::Field &field)
        {
            const double length = field.toDoubleOrInf();
            if (!(length > 0.0))
                field.fail("must be > 0 (or .inf for an infinite cylinder)");
            return length;
        }

        /// Mesh and octomap: a file placed by position/rpy and scaled (local q → pose·(scale·q)).
        void readPlacedFile(const yaml::Field &field, const fs::path &directory, Obstacle &o)
        {
            o.pose = readPlacement(field).transform();
            o.scale = field.has("scale") ? field.child("scale").toPositive() : 1.0;
            const yaml::Field file = field.child("file");
            o.file = file.toExistingFile(directory);
            try
            {
                if (o.type == Obstacle::Type::Mesh)
                    o.mesh = std::make_shared<const TriangleMesh>(detail::loadMesh(o.file));
                else
                    o.octree = loadOctomap(o.file);
            }
            catch (const InputError &e)
            {
                file.fail(e.what());
            }
        }

        /// `solid: true | false | auto` (default auto): a closed mesh is a solid, an open one a
        /// surface; a solid must be closed (environments/README.md "Meshes").
        bool readSolid(const yaml::Field &field, const Obstacle &o)
        {
            if (!field.has("solid"))
                return o.mesh->closed;
            const yaml::Field solid = field.child("solid");
            if (solid.node.IsScalar() && solid.node.Scalar() == "auto")
                return o.mesh->closed;
            bool value = false;
            if (!solid.node.IsScalar() || !YAML::convert<bool>::decode(solid.node, value))
                solid.fail("expected true, false or auto");
            if (value && !o.mesh->closed)
                solid.fail("obstacle '" + o.name + "' cannot be a solid: mesh '" + o.file + "' is not closed, its " +
                           detail::closedSurfaceDefect(*o.mesh) + " (give solid: false or auto to use it as a surface)");
            return value;
        }

        void readGeometry(const yaml::Field &field, const fs::path &directory, Obstacle &o)
        {
            switch (o.type)
            {
            case Obstacle::Type::Cylinder:
                field.expectKeys({"name", "type", "center", "axis", "radius", "length"});
                o.center = field.child("center").toVector3();
                o.axis = readUnitAxis(field.child("axis"));
                o.radius = field.child("radius").toPositive();
                o.length = readLength(field.child("length"));
                break;
            case Obstacle::Type::Box:
                field.expectKeys({"name", "type", "center", "size", "rpy"});
                o.center = field.child("center").toVector3();
                o.size = readPositiveSize(field.child("size"));
                o.pose = BasePose{o.center, readRpy(field)}.transform();
                break;
            case Obstacle::Type::Sphere:
                field.expectKeys({"name", "type", "center", "radius"});
                o.center = field.child("center").toVector3();
                o.radius = field.child("radius").toPositive();
                break;
            case Obstacle::Type::Capsule:
                // a == b is accepted: a capsule of zero length is a sphere.
                field.expectKeys({"name", "type", "a", "b", "radius"});
                o.a = field.child("a").toVector3();
                o.b = field.child("b").toVector3();
                o.radius = field.child("radius").toPositive();
                break;
            case Obstacle::Type::Mesh:
                field.expectKeys({"name", "type", "file", "position", "rpy", "scale", "solid"});
                readPlacedFile(field, directory, o);
                o.solid = readSolid(field, o);
                break;
            case Obstacle::Type::Octomap:
                field.expectKeys({"name", "type", "file", "position", "rpy", "scale"});
                readPlacedFile(field, directory, o);
                break;
            }
        }

        /// Finite values can still overflow once squared (distances, the renderer's camera): rejected
        /// here, where the file and key are known. A placed file's extent is its scale's doing.
        void requireRepresentableExtent(const yaml::Field &field, const Obstacle &o)
        {
            if (hasRepresentableExtent(o))
                return;
            const bool scaled = field.has("scale") && o.scale > 1.0;
            (scaled ? field.child("scale") : field)
                .fail("the obstacle's extent overflows (coordinates and sizes up to about 1e150 cm are representable)");
        }

        std::vector<Obstacle> readObstacles(const yaml::Field &list, const fs::path &directory)
        {
            std::vector<Obstacle> obstacles;
            std::set<std::string> names;
            for (std::size_t i = 0; i < list.size(); ++i)
            {
                const yaml::Field field = list.item(i);
                field.expectMap();
                Obstacle o;
                o.type = readType(field.child("type"));
                o.name = field.has("name") ? field.child("name").toString() : field.key;
                if (!names.insert(o.name).second)
                    field.child("name").fail("duplicate obstacle name");
                readGeometry(field, directory, o);
                requireRepresentableExtent(field, o);
                obstacles.push_back(std::move(o));
            }
            return obstacles;
        }

        /// Bends planar sections exactly in the base YZ plane (φ = ±π/2; π/2 when straight), the
        /// form the planar state space keeps.
        void snapToPlane(Shape &shape)
        {
            for (SectionShape &section : shape)
                section = fromBendingVector(section.s, bendingVector(section, MotionMode::PlanarYZ), MotionMode::PlanarYZ,
                                            M_PI / 2.0);
        }

        std::string describeShape(const SectionShape &shape)
        {
            std::ostringstream out;
            out << "s = " << shape.s << ", kappa = " << shape.kappa << ", phi = " << shape.phi;
            return out.str();
        }

        void requireWithinLimits(const yaml::Field &rows, const Robot &robot, const Shape &shape)
        {
            for (std::size_t i = 0; i < robot.size(); ++i)
            {
                const SectionLimitReport report = JonesLimits(robot.section(i)).report(shape[i]);
                if (!report.within)
                    rows.item(i).fail("section " + std::to_string(i + 1) + " (" + describeShape(shape[i]) +
                                      ") is outside its Jones limits: " + report.describe());
            }
        }

        void requirePlanar(const yaml::Field &rows, const Robot &robot, const Points &xyz)
        {
            const Eigen::Isometry3d toBase = robot.base().inverse();
            for (std::size_t i = 0; i < xyz.size(); ++i)
            {
                const double x = (toBase * xyz[i]).x();
                if (!(std::abs(x) <= planarTolerance))
                {
                    std::ostringstream why;
                    why << "motion planar_yz needs end-points with x = 0 in the base frame; section " << i + 1
                        << " ends at x = " << x;
                    rows.item(i).fail(why.str());
                }
            }
        }

        /// Reads `xyz` (world end-points, solved by IK) or `skp` (shapes, FK for the end-points).
        SceneConfiguration readConfiguration(const yaml::Field &field, const Robot &robot, MotionMode motion)
        {
            const bool hasXyz = field.has("xyz"), hasSkp = field.has("skp");
            if (hasXyz == hasSkp)
                field.fail("give exactly one of xyz (world end-points) or skp (per-section s, kappa, phi)");
            const yaml::Field rows = field.child(hasXyz ? "xyz" : "skp");
            const Points values = rows.toVector3List();
            if (values.size() != robot.size())
                rows.fail(std::to_string(values.size()) + " rows given, robot '" + robot.name() + "' has " +
                          std::to_string(robot.size()) + " sections");
            SceneConfiguration c;
            if (hasXyz)
            {
                c.xyz = values;
                c.shape.resize(robot.size());
                std::size_t failed = 0;
                const IkFailure failure = inverseKinematics(robot, c.xyz.data(), c.shape.data(), &failed);
                if (failure != IkFailure::None)
                    rows.item(failed).fail("inverse kinematics of section " + std::to_string(failed + 1) +
                                           " fails: " + toString(failure));
            }
            else
            {
                for (const Eigen::Vector3d &row : values)
                    c.shape.push_back({row[0], row[1], row[2]});
                c.xyz = forwardKinematics(robot, c.shape);
            }
            requireWithinLimits(rows, robot, c.shape);
            if (motion == MotionMode::PlanarYZ)
            {
                requirePlanar(rows, robot, c.xyz);
                snapToPlane(c.shape);
                c.xyz = forwardKinematics(robot, c.shape); // x exactly 0 again
            }
            return c;
        }

        Scene sceneFrom(const yaml::Field &root, const std::string &path, const fs::path &directory)
        {
            root.expectKeys({"robot", "base", "motion", "obstacles", "safety_margin", "interpolation", "start",
                             "waypoints", "goal"});

            Robot robot = readRobot(root.child("robot"), directory);
            if (root.has("base"))
            {
                const yaml::Field base = root.child("base");
                base.expectKeys({"position", "rpy"});
                robot.setBasePose(readPlacement(base));
            }
            const MotionMode motion = root.has("motion") ? readMotion(root.child("motion")) : MotionMode::Spatial;
            std::vector<Obstacle> obstacles =
                root.has("obstacles") ? readObstacles(root.child("obstacles"), directory) : std::vector<Obstacle>{};

            const yaml::Field start = root.child("start");
            start.expectKeys({"xyz", "skp"});
            SceneConfiguration startConfiguration = readConfiguration(start, robot, motion);

            std::vector<SceneConfiguration> waypoints;
            if (root.has("waypoints"))
            {
                const yaml::Field list = root.child("waypoints");
                for (std::size_t i = 0; i < list.size(); ++i)
                {
                    const yaml::Field waypoint = list.item(i);
                    waypoint.expectKeys({"xyz", "skp"});
                    waypoints.push_back(readConfiguration(waypoint, robot, motion));
                }
            }

            const yaml::Field goal = root.child("goal");
            goal.expectKeys({"xyz", "skp", "tolerance"});
            SceneConfiguration goalConfiguration = readConfiguration(goal, robot, motion);
            const double tolerance = goal.has("tolerance") ? goal.child("tolerance").toPositive() : 15.0;
            const double safetyMargin =
                root.has("safety_margin") ? root.child("safety_margin").toNonNegative() : 0.0;

            return Scene{path,
                         std::move(robot),
                         motion,
                         std::move(obstacles),
                         std::move(startConfiguration),
                         std::move(waypoints),
                         std::move(goalConfiguration),
                         tolerance,
                         safetyMargin,
                         root.has("interpolation") ? readInterpolation(root.child("interpolation"))
                                                   : ShapeInterpolation::ActuatorLengths};
        }
    } // namespace

    Scene loadScene(const std::string &path)
    {
        // Read first: it refuses a name that fs::absolute would throw on (an empty one).
        const yaml::Field root = yaml::loadFile(path);
        return sceneFrom(root, path, fs::absolute(path).parent_path());
    }

    Scene parseScene(const std::string &text, const std::string &name, const std::string &directory)
    {
        return sceneFrom(yaml::loadText(text, name), name, fs::absolute(directory));
    }

    void requireCollisionFree(const Scene &scene, const CollisionTest &inCollision)
    {
        std::ostringstream margin;
        margin << scene.safetyMargin;
        const std::string problem =
            "configuration is in collision with the obstacles" +
            (scene.safetyMargin > 0.0 ? " or within the safety_margin " + margin.str() + " cm of them" : "");
        const auto check = [&](const SceneConfiguration &c, const std::string &key)
        {
            if (inCollision(c.shape))
                throw InputError(scene.path + ": " + key + ": " + problem);
        };
        check(scene.start, "start");
        for (std::size_t i = 0; i < scene.waypoints.size(); ++i)
            check(scene.waypoints[i], "waypoints[" + std::to_string(i) + "]");
        check(scene.goal, "goal");
    }
} // namespace crplan
