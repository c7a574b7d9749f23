#include "crplan/collision/detail/CapsuleChain.hpp"

namespace crplan
{
    CapsuleChain::CapsuleChain(const Robot &robot, unsigned samplesPerSection)
        : sampler_(samplesPerSection)
    {
        const std::size_t segments = robot.size() * sampler_.pointsPerSection();
        radius_.reserve(segments);
        for (std::size_t i = 0; i < robot.size(); ++i)
            radius_.insert(radius_.end(), sampler_.pointsPerSection(), robot.section(i).radius);
        boxes_.resize(segments);
    }

    void CapsuleChain::update(const Robot &robot, const SectionShape *shape)
    {
        sampler_.sample(robot, shape, backbone_);
        bounds_.setEmpty();
        for (std::size_t k = 0; k < size(); ++k)
        {
            const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius_[k]);
            boxes_[k] = Eigen::AlignedBox3d(start(k).cwiseMin(end(k)) - r, start(k).cwiseMax(end(k)) + r);
            bounds_.extend(boxes_[k]);
        }
    }
} // namespace crplan
