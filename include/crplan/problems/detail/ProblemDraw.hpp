#pragma once
// One problem being drawn: its random stream, the robot and parameters, the scene text so far, and
// the certificate that start and goal stay within the limits and clear of the margin as obstacles
// are added (a candidate that breaks it is rejected, and the family draws another).
#include "crplan/core/Kinematics.hpp"
#include "crplan/core/Robot.hpp"
#include "crplan/problems/ProblemFamily.hpp"
#include "crplan/scene/Scene.hpp"

#include <Eigen/Core>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace crplan::detail
{
    /// A problem's draws: uniform numbers from the 53 high bits of mt19937_64, the same on every
    /// platform (the standard library's distributions are not specified bit for bit).
    class ProblemRandom
    {
    public:
        explicit ProblemRandom(std::uint64_t seed) : engine_(seed) {}
        double uniform(double lo, double hi);
        int integer(int lo, int hi); ///< lo … hi inclusive
        Eigen::Vector3d unitVector();
        double normal(); ///< standard normal (Box–Muller)
        std::uint32_t bits() { return std::uint32_t(engine_() >> 32); }

    private:
        std::mt19937_64 engine_;
    };

    /// Scene-file text of obstacles, written with exact numbers (environments/README.md format).
    std::string yamlVector(const Eigen::Vector3d &v);
    std::string cylinderText(const std::string &name, const Eigen::Vector3d &center, const Eigen::Vector3d &axis,
                             double radius, double length);
    std::string boxText(const std::string &name, const Eigen::Vector3d &center, const Eigen::Vector3d &size,
                        const Eigen::Vector3d &rpy);
    std::string sphereText(const std::string &name, const Eigen::Vector3d &center, double radius);
    std::string capsuleText(const std::string &name, const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius);
    std::string octomapText(const std::string &name, const std::string &file, const Eigen::Vector3d &position,
                            double scale);
    std::string meshText(const std::string &name, const std::string &file, const Eigen::Vector3d &position,
                         const Eigen::Vector3d &rpy, double scale);

    class ProblemDraw
    {
    public:
        ProblemDraw(const Robot &robot, const FamilyParameters &parameters, std::uint64_t seed, std::string name,
                    std::filesystem::path directory);

        ProblemRandom &random() { return random_; }
        const Robot &robot() const { return robot_; }
        double parameter(const std::string &name) const { return parameters_.at(name); }
        const std::string &name() const { return name_; }
        /// Where the scene file goes; families write their maps here too.
        const std::filesystem::path &directory() const { return directory_; }

        /// A limit-valid shape: arc lengths uniform, bending up to `bend` of each section's κ_max.
        Shape randomShape(double bend = 1.0);
        /// World end-points of a shape.
        Points endpoints(const Shape &shape) const { return forwardKinematics(robot_, shape); }
        /// Points along the body's backbone (every section at `perSection` arc fractions).
        std::vector<Eigen::Vector3d> backbone(const Shape &shape, int perSection = 8) const;

        /// Start and goal; true when both are certified in the scene without obstacles.
        bool setStartGoal(const Shape &start, const Shape &goal);
        /// Adds an obstacle (its scene-file mapping) when start and goal stay certified with it.
        bool tryAdd(const std::string &obstacle);
        std::size_t obstacleCount() const { return obstacles_.size(); }

        /// The scene file's text (with a comment naming the problem).
        std::string sceneText() const;

    private:
        std::string textWith(const std::vector<std::string> &obstacles) const;
        bool certified(const std::vector<std::string> &obstacles) const;

        const Robot &robot_;
        const FamilyParameters &parameters_;
        ProblemRandom random_;
        std::string name_;
        std::filesystem::path directory_;
        Shape start_, goal_;
        std::vector<std::string> obstacles_;
    };

    /// Each family's generator: draws one problem into `draw` (start, goal and obstacles), false when
    /// this attempt found no certified problem (the caller redraws from the same stream).
    bool drawPipes(ProblemDraw &draw);
    bool drawShelf(ProblemDraw &draw);
    bool drawClutter(ProblemDraw &draw);
    bool drawOpening(ProblemDraw &draw);
    /// `geb079`: the bundled building map (metres), loaded once per set.
    bool drawScan(ProblemDraw &draw, const octomap::OcTree &geb079);
} // namespace crplan::detail
