#include "crplan/core/Robot.hpp"

#include "crplan/core/Error.hpp"

#include <cmath>
#include <sstream>

namespace crplan
{
    Eigen::Isometry3d BasePose::transform() const
    {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translate(position);
        t.rotate(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
        return t;
    }

    namespace
    {
        [[noreturn]] void reject(const std::string &source, std::size_t i, const char *field, double value,
                                 const char *requirement)
        {
            std::ostringstream msg;
            msg << source << ": sections[" << i << "]." << field << " = " << value << " " << requirement;
            throw InputError(msg.str());
        }

        void validate(const std::string &source, std::size_t i, const SectionParams &p)
        {
            const std::pair<const char *, double> positive[] = {
                {"l_min", p.lMin}, {"l_max", p.lMax}, {"d", p.d}, {"radius", p.radius}};
            for (const auto &[field, value] : positive)
                if (!std::isfinite(value) || value <= 0.0)
                    reject(source, i, field, value, "must be a finite number > 0");
            if (!std::isfinite(p.deadLength) || p.deadLength < 0.0)
                reject(source, i, "dead_length", p.deadLength, "must be a finite number >= 0");
            if (!(p.lMin < p.lMax))
                reject(source, i, "l_max", p.lMax, ("must exceed l_min = " + std::to_string(p.lMin)).c_str());
        }
    }  // namespace

    Robot::Robot(std::string name, std::vector<SectionParams> sections, BasePose base, const std::string &source)
      : name_(std::move(name)), sections_(std::move(sections))
    {
        if (sections_.empty())
            throw InputError(source + ": sections must list at least one section");
        for (std::size_t i = 0; i < sections_.size(); ++i)
            validate(source, i, sections_[i]);
        setBasePose(base);
    }

    void Robot::setBasePose(const BasePose &pose)
    {
        if (!pose.position.allFinite() || !pose.rpy.allFinite())
        {
            std::ostringstream msg;
            msg << "robot '" << name_ << "': base pose must be finite (position " << pose.position.transpose()
                << ", rpy " << pose.rpy.transpose() << ")";
            throw InputError(msg.str());
        }
        basePose_ = pose;
        base_ = pose.transform();
    }

    void Robot::expectOnePerSection(std::size_t count, const std::string &what) const
    {
        if (count != sections_.size())
            throw InputError(what + ": " + std::to_string(count) + " given for the " +
                             std::to_string(sections_.size()) + "-section robot '" + name_ + "'");
    }

    double Robot::reach() const
    {
        double r = 0.0;
        for (const auto &s : sections_)
            r += s.lMax + s.deadLength;
        return r;
    }

    Robot withSectionsRepeated(const Robot &robot, std::size_t count)
    {
        std::vector<SectionParams> sections;
        for (std::size_t i = 0; i < count; ++i)
            sections.push_back(robot.section(i % robot.size()));
        return Robot(robot.name() + " x" + std::to_string(count), std::move(sections), robot.basePose());
    }
}  // namespace crplan
