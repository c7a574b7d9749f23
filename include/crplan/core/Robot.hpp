#pragma once
// The manipulator model of docs/kinematics.md §1: a serial chain of constant-curvature sections on a base pose.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace crplan
{
    /// Per-section constants (docs/kinematics.md §1). Lengths in cm.
    struct SectionParams
    {
        double lMin{0.0};         ///< shortest actuator length (also the shortest arc length)
        double lMax{0.0};         ///< longest actuator length
        double d{0.0};            ///< actuator distance from the backbone
        double deadLength{0.0};   ///< rigid piece at the distal end, along the end tangent
        double radius{0.0};       ///< body radius used for collision

        double midLength() const { return 0.5 * (lMin + lMax); }
    };

    /// Where the robot's base sits in the world: position plus roll/pitch/yaw (rad, applied
    /// as R = Rz(yaw)·Ry(pitch)·Rx(roll)).
    struct BasePose
    {
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        Eigen::Vector3d rpy{Eigen::Vector3d::Zero()};

        Eigen::Isometry3d transform() const;
        bool isIdentity() const { return position.isZero(0.0) && rpy.isZero(0.0); }
    };

    class Robot
    {
    public:
        /// Validates every parameter; throws InputError naming `source` and the offending field.
        Robot(std::string name, std::vector<SectionParams> sections, BasePose base = {},
              const std::string &source = "robot");

        const std::string &name() const { return name_; }
        const std::vector<SectionParams> &sections() const { return sections_; }
        const SectionParams &section(std::size_t i) const { return sections_[i]; }
        std::size_t size() const { return sections_.size(); }

        /// Throws InputError unless `count` items (shapes, end-points, …) were given for `what`,
        /// one per section: the array entry points read exactly size() of them.
        void expectOnePerSection(std::size_t count, const std::string &what) const;

        const BasePose &basePose() const { return basePose_; }
        const Eigen::Isometry3d &base() const { return base_; }
        void setBasePose(const BasePose &pose);

        /// Upper bound on the distance from the base to any body point (all sections at l_max).
        double reach() const;

    private:
        std::string name_;
        std::vector<SectionParams> sections_;
        BasePose basePose_;
        Eigen::Isometry3d base_{Eigen::Isometry3d::Identity()};
    };

    /// `robot`'s sections repeated cyclically to `count` sections (benchmarks of longer chains),
    /// named "<name> x<count>", on the same base pose. InputError when `count` is 0.
    Robot withSectionsRepeated(const Robot &robot, std::size_t count);
}  // namespace crplan
