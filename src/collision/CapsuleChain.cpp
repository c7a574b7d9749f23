#include "crplan/collision/detail/CapsuleChain.hpp"

namespace crplan
{
    detail::CapsuleChain::CapsuleChain(const Robot &robot, unsigned samplesPerSection)
        : sampler_(samplesPerSection)
    {
        for (std::size_t i = 0; i < robot.size(); ++i)
            sectionRadius_.push_back(robot.section(i).radius);
        const std::size_t segments = robot.size() * sampler_.pointsPerSection();
        radius_.resize(segments);
        boxes_.resize(segments);
    }

    void detail::CapsuleChain::update(const Robot &robot, const SectionShape *shape)
    {
        sampler_.sample(robot, shape, backbone_);
        const unsigned perSection = sampler_.pointsPerSection(), m = sampler_.samplesPerSection();
        for (std::size_t i = 0, k = 0; i < robot.size(); ++i)
        {
            // The section's m arc chords first, then its two straight dead-length segments.
            const double arc = sectionRadius_[i] + arcChordSagitta(shape[i], m);
            for (unsigned j = 0; j < perSection; ++j, ++k)
                radius_[k] = j < m ? arc : sectionRadius_[i];
        }
        bounds_.setEmpty();
        for (std::size_t k = 0; k < size(); ++k)
        {
            const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius_[k]);
            boxes_[k] = Eigen::AlignedBox3d(start(k).cwiseMin(end(k)) - r, start(k).cwiseMax(end(k)) + r);
            bounds_.extend(boxes_[k]);
        }
    }
} // namespace crplan
