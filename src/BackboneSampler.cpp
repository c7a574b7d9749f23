#include "crplan/BackboneSampler.hpp"

#include "crplan/Error.hpp"

namespace crplan
{
    BackboneSampler::BackboneSampler(unsigned samplesPerSection) : m_(samplesPerSection)
    {
        if (m_ == 0)
            throw InputError("backbone sampler: samples per section must be at least 1");
    }

    void BackboneSampler::sample(const Robot &robot, const SectionShape *shape, Backbone &out) const
    {
        const std::size_t total = 1 + robot.size() * pointsPerSection();
        out.points.resize(total);
        out.section.resize(total);
        Frame frame{robot.base().rotation(), robot.base().translation()};
        out.points[0] = frame.p;
        out.section[0] = 0;
        std::size_t k = 1;
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            for (unsigned j = 1; j <= m_; ++j, ++k)
            {
                out.points[k] = frame.apply(sectionPoint(shape[i], double(j) / m_));
                out.section[k] = unsigned(i);
            }
            const Eigen::Vector3d end = out.points[k - 1];
            frame.R = frame.R * sectionRotation(shape[i]);
            const double dead = robot.section(i).dead_length;
            out.points[k] = end + 0.5 * dead * frame.R.col(2);
            out.points[k + 1] = end + dead * frame.R.col(2);
            out.section[k] = out.section[k + 1] = unsigned(i);
            k += 2;
            frame.p = out.points[k - 1];
        }
    }

    Backbone BackboneSampler::sample(const Robot &robot, const Shape &shape) const
    {
        robot.expectOnePerSection(shape.size(), "backbone sampler: section shapes");
        Backbone b;
        sample(robot, shape.data(), b);
        return b;
    }
}  // namespace crplan
