#include "crplan/problems/detail/ProblemDraw.hpp"

#include "crplan/base/ShapeSampling.hpp"
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/BackboneSampler.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/io/ExactDecimal.hpp"
#include "crplan/scene/SceneLoader.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

namespace crplan::detail
{
    double ProblemRandom::uniform(double lo, double hi)
    {
        const double u = double(engine_() >> 11) * 0x1.0p-53; // [0, 1)
        return lo + (hi - lo) * u;
    }

    int ProblemRandom::integer(int lo, int hi)
    {
        const auto span = std::uint64_t(hi - lo + 1);
        return lo + int(engine_() % span); // the bias of a modulus this small is immaterial here
    }

    Eigen::Vector3d ProblemRandom::unitVector()
    {
        const double z = uniform(-1.0, 1.0), a = uniform(0.0, 2.0 * M_PI), r = std::sqrt(1.0 - z * z);
        return {r * std::cos(a), r * std::sin(a), z};
    }

    double ProblemRandom::normal()
    {
        const double u = 1.0 - uniform(0.0, 1.0); // (0, 1]
        return std::sqrt(-2.0 * std::log(u)) * std::cos(uniform(0.0, 2.0 * M_PI));
    }

    std::string yamlVector(const Eigen::Vector3d &v)
    {
        return "[" + io::exactDecimal(v.x()) + ", " + io::exactDecimal(v.y()) + ", " + io::exactDecimal(v.z()) + "]";
    }

    namespace
    {
        std::string quoted(const std::string &text) { return nlohmann::json(text).dump(); }
    } // namespace

    std::string cylinderText(const std::string &name, const Eigen::Vector3d &center, const Eigen::Vector3d &axis,
                             double radius, double length)
    {
        return "{name: " + quoted(name) + ", type: cylinder, center: " + yamlVector(center) + ", axis: " +
               yamlVector(axis) + ", radius: " + io::exactDecimal(radius) + ", length: " + io::exactDecimal(length) + "}";
    }

    std::string boxText(const std::string &name, const Eigen::Vector3d &center, const Eigen::Vector3d &size,
                        const Eigen::Vector3d &rpy)
    {
        return "{name: " + quoted(name) + ", type: box, center: " + yamlVector(center) + ", size: " + yamlVector(size) +
               ", rpy: " + yamlVector(rpy) + "}";
    }

    std::string sphereText(const std::string &name, const Eigen::Vector3d &center, double radius)
    {
        return "{name: " + quoted(name) + ", type: sphere, center: " + yamlVector(center) +
               ", radius: " + io::exactDecimal(radius) + "}";
    }

    std::string capsuleText(const std::string &name, const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius)
    {
        return "{name: " + quoted(name) + ", type: capsule, a: " + yamlVector(a) + ", b: " + yamlVector(b) +
               ", radius: " + io::exactDecimal(radius) + "}";
    }

    std::string octomapText(const std::string &name, const std::string &file, const Eigen::Vector3d &position,
                            double scale)
    {
        return "{name: " + quoted(name) + ", type: octomap, file: " + quoted(file) + ", position: " +
               yamlVector(position) + ", scale: " + io::exactDecimal(scale) + "}";
    }

    std::string meshText(const std::string &name, const std::string &file, const Eigen::Vector3d &position,
                         const Eigen::Vector3d &rpy, double scale)
    {
        return "{name: " + quoted(name) + ", type: mesh, file: " + quoted(file) + ", position: " + yamlVector(position) +
               ", rpy: " + yamlVector(rpy) + ", scale: " + io::exactDecimal(scale) + "}";
    }

    ProblemDraw::ProblemDraw(const Robot &robot, const FamilyParameters &parameters, std::uint64_t seed,
                             std::string name, std::filesystem::path directory)
        : robot_(robot)
        , parameters_(parameters)
        , random_(seed)
        , name_(std::move(name))
        , directory_(std::move(directory))
    {
    }

    Shape ProblemDraw::randomShape(double bend)
    {
        ompl::RNG rng(random_.bits()); // a local seed: OMPL's global seed generator is not touched
        Shape shape = sampleShape(robot_, rng);
        for (SectionShape &section : shape)
            section.kappa *= bend;
        return shape;
    }

    std::vector<Eigen::Vector3d> ProblemDraw::backbone(const Shape &shape, int perSection) const
    {
        return BackboneSampler(unsigned(perSection)).sample(robot_, shape).points;
    }

    bool ProblemDraw::setStartGoal(const Shape &start, const Shape &goal)
    {
        start_ = start;
        goal_ = goal;
        obstacles_.clear();
        return certified(obstacles_);
    }

    bool ProblemDraw::tryAdd(const std::string &obstacle)
    {
        std::vector<std::string> with = obstacles_;
        with.push_back(obstacle);
        if (!certified(with))
            return false;
        obstacles_ = std::move(with);
        return true;
    }

    std::string ProblemDraw::sceneText() const { return textWith(obstacles_); }

    namespace
    {
        std::string shapeRows(const Shape &shape)
        {
            std::string rows;
            for (const SectionShape &section : shape)
                rows += std::string(rows.empty() ? "" : ", ") + "[" + io::exactDecimal(section.s) + ", " +
                        io::exactDecimal(section.kappa) + ", " + io::exactDecimal(section.phi) + "]";
            return "[" + rows + "]";
        }

        std::string robotText(const Robot &robot)
        {
            std::string text = "robot:\n  name: " + quoted(robot.name()) + "\n  sections:\n";
            for (const SectionParams &p : robot.sections())
                text += "    - {l_min: " + io::exactDecimal(p.lMin) + ", l_max: " + io::exactDecimal(p.lMax) +
                        ", d: " + io::exactDecimal(p.d) + ", dead_length: " + io::exactDecimal(p.deadLength) +
                        ", radius: " + io::exactDecimal(p.radius) + "}\n";
            return text;
        }
    } // namespace

    std::string ProblemDraw::textWith(const std::vector<std::string> &obstacles) const
    {
        std::ostringstream text;
        text << "# " << name_ << ": a generated problem (crplan problems generate; docs/problems.md).\n"
             << robotText(robot_) << "motion: spatial\n"
             << "safety_margin: " << io::exactDecimal(parameter("margin")) << "\n";
        if (!obstacles.empty())
        {
            text << "obstacles:\n";
            for (const std::string &o : obstacles)
                text << "  - " << o << "\n";
        }
        text << "start: {skp: " << shapeRows(start_) << "}\n"
             << "goal: {skp: " << shapeRows(goal_) << ", tolerance: " << io::exactDecimal(parameter("tolerance"))
             << "}\n";
        return text.str();
    }

    bool ProblemDraw::certified(const std::vector<std::string> &obstacles) const
    {
        if (!withinLimits(robot_, start_.data()) || !withinLimits(robot_, goal_.data()))
            return false;
        // The scene as its file will read, so the certificate is about exactly what is written.
        const Scene scene = parseScene(textWith(obstacles), name_ + ".yaml", directory_.string());
        const CollisionWorld world(scene);
        const double needed = scene.safetyMargin + parameter("slack");
        for (const Shape *shape : {&scene.start.shape, &scene.goal.shape})
            if (world.obstacleCount() > 0 && !(world.clearance(shape->data()) > needed))
                return false;
        return true;
    }
} // namespace crplan::detail
