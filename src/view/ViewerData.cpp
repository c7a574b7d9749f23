#include "crplan/view/detail/ViewerData.hpp"

#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/BackboneSampler.hpp"
#include "crplan/core/BendingVector.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/InputBounds.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/view/detail/ExposedFaces.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace crplan::view::detail
{
    namespace
    {
        using nlohmann::json;

        /// Coordinates are written to 1 µm (1e-4 cm), far below anything a screen shows, which keeps
        /// the numbers short (an octomap's voxels are most of a page).
        double rounded(double value)
        {
            return std::round(value * 1e4) / 1e4;
        }

        json point(const Eigen::Vector3d &p)
        {
            return {rounded(p.x()), rounded(p.y()), rounded(p.z())};
        }

        void appendPoint(json &flat, const Eigen::Vector3d &p)
        {
            for (int i = 0; i < 3; ++i)
                flat.push_back(rounded(p[i]));
        }

        /// three.js' quaternion order (x, y, z, w).
        json quaternion(const Eigen::Matrix3d &rotation)
        {
            const Eigen::Quaterniond q(rotation);
            return {q.x(), q.y(), q.z(), q.w()};
        }

        json boxOf(const Eigen::AlignedBox3d &box)
        {
            return {{"min", point(box.min())}, {"max", point(box.max())}};
        }

        /// An infinite cylinder is drawn across the scene's bounds: twice their diagonal long,
        /// centred where its axis passes closest to their centre.
        json cylinderData(const Obstacle &o, const Eigen::AlignedBox3d &sceneBounds)
        {
            Eigen::Vector3d center = o.center;
            double length = o.length;
            if (o.isInfinite())
            {
                center = o.center + o.axis * o.axis.dot(sceneBounds.center() - o.center);
                length = 2.0 * sceneBounds.diagonal().norm();
            }
            return {{"center", point(center)},
                    {"axis", point(o.axis)},
                    {"radius", o.radius},
                    {"length", length},
                    {"infinite", o.isInfinite()}};
        }

        json meshData(const Obstacle &o)
        {
            json vertices = json::array(), triangles = json::array();
            for (const Eigen::Vector3d &v : o.mesh->vertices)
                appendPoint(vertices, o.pose * (o.scale * v));
            for (const Eigen::Vector3i &t : o.mesh->triangles)
                for (int i = 0; i < 3; ++i)
                    triangles.push_back(t[i]);
            return {{"vertices", vertices}, {"triangles", triangles}};
        }

        /// The occupied leaves that show a face, grouped by edge length (pruned leaves are larger):
        /// centres in the world and each one's exposed-face bits (docs/viewer.md "Octomap voxels").
        json octomapData(const Obstacle &o)
        {
            std::map<double, std::pair<json, json>> bySize; // size → (centres, face bits)
            for (const ExposedLeaf &leaf : exposedLeaves(*o.octree))
            {
                auto &[centres, faces] =
                    bySize.try_emplace(o.scale * leaf.size, json::array(), json::array()).first->second;
                const octomap::point3d &c = leaf.centre;
                appendPoint(centres, o.pose * (o.scale * Eigen::Vector3d(c.x(), c.y(), c.z())));
                faces.push_back(leaf.faces);
            }
            json groups = json::array();
            for (auto &[size, leaves] : bySize)
                groups.push_back({{"size", rounded(size)},
                                  {"centres", std::move(leaves.first)},
                                  {"faces", std::move(leaves.second)}});
            return {{"rotation", quaternion(o.pose.linear())}, {"voxels", groups}};
        }

        json obstacleData(const Obstacle &o, const Eigen::AlignedBox3d &sceneBounds)
        {
            json data;
            switch (o.type)
            {
            case Obstacle::Type::Cylinder:
                data = cylinderData(o, sceneBounds);
                break;
            case Obstacle::Type::Box:
                data = {{"center", point(o.pose.translation())},
                        {"size", point(o.size)},
                        {"rotation", quaternion(o.pose.linear())}};
                break;
            case Obstacle::Type::Sphere:
                data = {{"center", point(o.center)}, {"radius", o.radius}};
                break;
            case Obstacle::Type::Capsule:
                data = {{"a", point(o.a)}, {"b", point(o.b)}, {"radius", o.radius}};
                break;
            case Obstacle::Type::Mesh:
                data = meshData(o);
                break;
            case Obstacle::Type::Octomap:
                data = octomapData(o);
                break;
            }
            data["type"] = toString(o.type);
            data["name"] = o.name;
            return data;
        }

        void checkShape(const Robot &robot, const Shape &shape, const std::string &where)
        {
            robot.expectOnePerSection(shape.size(), where);
            for (std::size_t i = 0; i < shape.size(); ++i)
            {
                const SectionShape &q = shape[i];
                if (!std::isfinite(q.s) || !std::isfinite(q.kappa) || !std::isfinite(q.phi) || !(q.s > 0.0) ||
                    q.kappa < 0.0)
                    throw InputError(where + ": section " + std::to_string(i) +
                                     " needs finite s > 0, kappa >= 0 "
                                     "and phi");
            }
            // Finite s and kappa can still bend by an overflowing angle s·kappa (kappa = 1e308).
            for (const Eigen::Vector3d &end : forwardKinematics(robot, shape))
                if (!end.allFinite())
                    throw InputError(where + ": an end-point is not finite (s times kappa overflows)");
        }

        /// κ/κ_max(s, φ): how much of the Jones limits' curvature a section uses (null where κ_max = 0,
        /// outside [l_min, l_max]).
        json curvatureShare(const JonesLimits &limits, const SectionShape &q)
        {
            const double kappaMax = limits.kappaMax(q.s, q.phi);
            if (kappaMax > 0.0)
                return q.kappa / kappaMax;
            return q.kappa == 0.0 ? json(0.0) : json(nullptr);
        }

        /// Each section's polyline: the previous section's last backbone point (the base for the
        /// first), then its own samples, as the collision body's capsule chain joins them.
        json bodyData(const Backbone &backbone, std::size_t sections)
        {
            json body = json::array();
            for (std::size_t i = 0; i < sections; ++i)
                body.push_back(json::array());
            for (std::size_t k = 1; k < backbone.points.size(); ++k)
            {
                json &polyline = body[backbone.section[k]];
                if (polyline.empty())
                    appendPoint(polyline, backbone.points[k - 1]);
                appendPoint(polyline, backbone.points[k]);
            }
            return body;
        }

        /// Everything the page shows of one configuration.
        class StateWriter
        {
        public:
            StateWriter(const Scene &scene)
                : robot_(scene.robot)
                , world_(scene)
            {
            }

            json operator()(const Shape &shape, const std::string &where) const
            {
                checkShape(robot_, shape, where);
                json skp = json::array(), actuators = json::array(), share = json::array(), within = json::array();
                for (std::size_t i = 0; i < shape.size(); ++i)
                {
                    const JonesLimits limits(robot_.section(i));
                    skp.push_back({shape[i].s, shape[i].kappa, shape[i].phi});
                    const auto lengths = limits.actuatorLengths(shape[i]);
                    actuators.push_back({lengths[0], lengths[1], lengths[2]});
                    share.push_back(curvatureShare(limits, shape[i]));
                    within.push_back(limits.contains(shape[i]));
                }
                json ends = json::array();
                for (const Eigen::Vector3d &p : forwardKinematics(robot_, shape))
                    ends.push_back(point(p));
                const double clearance = world_.clearance(shape.data());
                return {{"skp", skp},
                        {"ends", ends},
                        {"body", bodyData(sampler_.sample(robot_, shape), robot_.size())},
                        {"actuators", actuators},
                        {"curvatureShare", share},
                        {"withinLimits", within},
                        {"clearance", std::isfinite(clearance) ? json(clearance) : json(nullptr)}};
            }

        private:
            const Robot &robot_;
            CollisionWorld world_;
            BackboneSampler sampler_;
        };

        /// End-points move at most about this far (cm) from one frame of a path to the next.
        constexpr double frameStep = 2.0;
        /// A path edge is shown in at most this many frames, however long it is.
        constexpr std::size_t maxFramesPerEdge = 200;

        /// Frames from path state a to b (a included, b not) for a step of about frameStep cm.
        std::size_t edgeFrameCount(const Robot &robot, const Shape &a, const Shape &b)
        {
            const Points from = forwardKinematics(robot, a), to = forwardKinematics(robot, b);
            double longest = 0.0;
            for (std::size_t i = 0; i < from.size(); ++i)
                longest = std::max(longest, (to[i] - from[i]).norm());
            return std::clamp<std::size_t>(std::size_t(std::ceil(longest / frameStep)), 1, maxFramesPerEdge);
        }

        /// Frames between path states a and b (a included, b not), `count` of them: the scene's
        /// motion model (docs/motion-model.md §1), fine enough that the animation shows the motion
        /// that was certified, not a blend of distant states' pictures.
        std::vector<Shape> edgeFrames(const Scene &scene, const Shape &a, const Shape &b, std::size_t count)
        {
            std::vector<Shape> frames(count, a);
            for (std::size_t k = 1; k < count; ++k)
                for (std::size_t i = 0; i < a.size(); ++i)
                    frames[k][i] = interpolateShape(scene.robot.section(i), scene.motionMode, scene.interpolation,
                                                    a[i], b[i], double(k) / double(count));
            return frames;
        }

        /// How a page shows its paths within bounds::viewerFrames frames (docs/viewer.md §2): every
        /// `stride`-th state and the last one, and at most `framesPerEdge` frames from one state to
        /// the next. Paths of fewer states than the bound keep all their states and lose frames
        /// between them first; longer ones show every stride-th state only, with no frames in
        /// between (those states are not neighbours: no motion between them was certified).
        struct FramePlan
        {
            std::size_t stride{1};
            std::size_t framesPerEdge{maxFramesPerEdge};
            /// Per path, the uncapped frame count of each edge (with stride 1).
            std::vector<std::vector<std::size_t>> edgeCounts;
        };

        std::size_t shownStates(std::size_t states, std::size_t stride)
        {
            return states == 0 ? 0 : (states - 1 + stride - 1) / stride + 1;
        }

        FramePlan framePlan(const Scene &scene, const std::vector<ViewerPath> &paths)
        {
            constexpr std::size_t bound = bounds::viewerFrames;
            if (paths.size() > bound)
                throw InputError("view: " + std::to_string(paths.size()) + " paths, more than the " +
                                 std::to_string(bound) + " frames a viewer page may show");
            FramePlan plan;
            const auto frames = [&](std::size_t stride)
            {
                std::size_t total = 0;
                for (const ViewerPath &path : paths)
                    total += shownStates(path.states.size(), stride);
                return total;
            };
            const std::size_t states = frames(1);
            if (states > bound)
            {
                plan.framesPerEdge = 1;
                plan.stride = states / bound;
                while (frames(plan.stride) > bound)
                    ++plan.stride;
                return plan;
            }
            for (const ViewerPath &path : paths)
            {
                std::vector<std::size_t> &counts = plan.edgeCounts.emplace_back();
                for (std::size_t i = 0; i + 1 < path.states.size(); ++i)
                    counts.push_back(edgeFrameCount(scene.robot, path.states[i], path.states[i + 1]));
            }
            // The largest cap on an edge's frames that keeps the page within the bound (1: states only).
            const auto total = [&](std::size_t cap)
            {
                std::size_t sum = states;
                for (const auto &counts : plan.edgeCounts)
                    for (const std::size_t count : counts)
                        sum += std::min(count, cap) - 1;
                return sum;
            };
            if (total(maxFramesPerEdge) > bound)
            {
                std::size_t low = 1, high = maxFramesPerEdge;
                while (low < high)
                {
                    const std::size_t middle = (low + high + 1) / 2;
                    if (total(middle) <= bound)
                        low = middle;
                    else
                        high = middle - 1;
                }
                plan.framesPerEdge = low;
            }
            return plan;
        }

        std::string stateName(const ViewerPath &path, std::size_t i)
        {
            return "path " + path.label + ": states[" + std::to_string(i) + "]";
        }

        /// Every state checked before any is measured or shown.
        void checkPath(const Robot &robot, const ViewerPath &path)
        {
            if (path.states.empty())
                throw InputError("path " + path.label + ": no states");
            for (std::size_t i = 0; i < path.states.size(); ++i)
                checkShape(robot, path.states[i], stateName(path, i));
        }

        json pathFrames(const Scene &scene, const StateWriter &state, const ViewerPath &path, const FramePlan &plan,
                        std::size_t index)
        {
            const std::size_t last = path.states.size() - 1;
            json frames = json::array(), stateFrames = json::array();
            for (std::size_t i = 0;; i = std::min(i + plan.stride, last))
            {
                stateFrames.push_back(frames.size());
                frames.push_back(state(path.states[i], stateName(path, i)));
                if (i == last)
                    break;
                if (plan.stride > 1)
                    continue;
                const std::size_t count = std::min(plan.edgeCounts[index][i], plan.framesPerEdge);
                const std::vector<Shape> between = edgeFrames(scene, path.states[i], path.states[i + 1], count);
                for (std::size_t k = 1; k < between.size(); ++k)
                    frames.push_back(state(between[k], stateName(path, i) + " (interpolated)"));
            }
            const std::string label = plan.stride == 1 ? path.label
                                                       : path.label + ": one state in " + std::to_string(plan.stride) +
                                                             " of " + std::to_string(path.states.size());
            return {{"label", label}, {"frames", frames}, {"stateFrames", stateFrames}};
        }

        json robotData(const Robot &robot)
        {
            json sections = json::array();
            for (const SectionParams &p : robot.sections())
                sections.push_back({{"lMin", p.lMin},
                                    {"lMax", p.lMax},
                                    {"d", p.d},
                                    {"deadLength", p.deadLength},
                                    {"radius", p.radius},
                                    {"kappaBound", JonesLimits(p).kappaBound()}});
            return {{"name", robot.name()},
                    {"base", point(robot.base().translation())},
                    {"reach", robot.reach()},
                    {"sections", sections}};
        }

        /// The box of every shown configuration's body, grown by the largest section radius: what
        /// the camera frames first (the arm, not the whole map).
        json armBox(const json &configurations, const json &paths, double radius)
        {
            Eigen::AlignedBox3d box;
            const auto extend = [&box](const json &state)
            {
                for (const json &polyline : state["body"])
                    for (std::size_t k = 0; k + 2 < polyline.size(); k += 3)
                        box.extend(Eigen::Vector3d(polyline[k], polyline[k + 1], polyline[k + 2]));
            };
            for (const json &c : configurations)
                extend(c["state"]);
            for (const json &path : paths)
                for (const json &state : path["frames"])
                    extend(state);
            return boxOf(Eigen::AlignedBox3d(box.min().array() - radius, box.max().array() + radius));
        }
    } // namespace

    json viewerData(const Scene &scene, const std::vector<ViewerPath> &paths)
    {
        const StateWriter state(scene);
        json configurations = json::array();
        configurations.push_back({{"label", "start"}, {"state", state(scene.start.shape, "start")}});
        for (std::size_t i = 0; i < scene.waypoints.size(); ++i)
        {
            const std::string label = "waypoint " + std::to_string(i + 1);
            configurations.push_back({{"label", label}, {"state", state(scene.waypoints[i].shape, label)}});
        }
        configurations.push_back(
            {{"label", "goal"}, {"state", state(scene.goal.shape, "goal")}, {"tolerance", scene.goalTolerance}});

        for (const ViewerPath &path : paths)
            checkPath(scene.robot, path);
        const FramePlan plan = framePlan(scene, paths);
        json pathData = json::array();
        for (std::size_t p = 0; p < paths.size(); ++p)
            pathData.push_back(pathFrames(scene, state, paths[p], plan, p));

        const Eigen::AlignedBox3d bounds = scene.bounds();
        json obstacles = json::array();
        for (const Obstacle &o : scene.obstacles)
            obstacles.push_back(obstacleData(o, bounds));

        double radius = 0.0;
        for (const SectionParams &p : scene.robot.sections())
            radius = std::max(radius, p.radius);
        json data = {{"scene", scene.path},    {"robot", robotData(scene.robot)},  {"bounds", boxOf(bounds)},
                     {"obstacles", obstacles}, {"configurations", configurations}, {"paths", pathData}};
        data["armBox"] = armBox(data["configurations"], data["paths"], radius);
        return data;
    }
} // namespace crplan::view::detail
