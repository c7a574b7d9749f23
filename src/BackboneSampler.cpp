#include "crplan/BackboneSampler.hpp"

#include "crplan/Error.hpp"

#include <algorithm>
#include <cmath>

namespace crplan
{
    BackboneSampler::BackboneSampler(unsigned samplesPerSection) : m_(samplesPerSection)
    {
        if (m_ == 0)
            throw InputError("backbone sampler: samples per section must be at least 1");
    }

    namespace
    {
        /// sin(x)/x, exact to rounding near 0.
        double sinc(double x) { return std::abs(x) < 1e-4 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }
    }  // namespace

    void BackboneSampler::sample(const Robot &robot, const SectionShape *shape, Backbone &out) const
    {
        const std::size_t total = 1 + robot.size() * pointsPerSection();
        out.points.resize(total);
        out.section.resize(total);
        Frame frame{robot.base().rotation(), robot.base().translation()};
        out.points[0] = frame.p;
        out.section[0] = 0;
        for (std::size_t i = 0, k = 1; i < robot.size(); ++i, k += pointsPerSection())
        {
            sampleSection(shape[i], robot.section(i).dead_length, frame, &out.points[k]);
            std::fill_n(out.section.begin() + std::ptrdiff_t(k), pointsPerSection(), unsigned(i));
        }
    }

    void BackboneSampler::sampleSection(const SectionShape &sh, double deadLength, Frame &frame,
                                        Eigen::Vector3d *out) const
    {
        // Consecutive arc samples (eq. 33 at t = j/m) are joined by chords of length
        // 2·sin(δ/2)/κ = (s/m)·sinc(δ/2), δ = θ/m, pointing (j − ½)·δ away from the base
        // tangent within the bending plane: one rotation per step instead of trigonometry per
        // sample, and no division by κ.
        const double step = sh.theta() / m_;
        const double chord = sh.s / m_ * sinc(0.5 * step);
        const Eigen::Vector3d bend = frame.R * Eigen::Vector3d(std::cos(sh.phi), std::sin(sh.phi), 0.0);
        const Eigen::Vector3d tangent = frame.R.col(2);
        const double cosStep = std::cos(step), sinStep = std::sin(step);
        double c = std::cos(0.5 * step), s = std::sin(0.5 * step);
        Eigen::Vector3d p = frame.p;
        for (unsigned j = 0; j < m_; ++j)
        {
            p += chord * (s * bend + c * tangent);
            out[j] = p;
            const double next = c * cosStep - s * sinStep;
            s = s * cosStep + c * sinStep;
            c = next;
        }
        frame.R = frame.R * sectionRotation(sh);
        out[m_] = p + 0.5 * deadLength * frame.R.col(2);
        out[m_ + 1] = p + deadLength * frame.R.col(2);
        frame.p = out[m_ + 1];
    }

    Backbone BackboneSampler::sample(const Robot &robot, const Shape &shape) const
    {
        robot.expectOnePerSection(shape.size(), "backbone sampler: section shapes");
        Backbone b;
        sample(robot, shape.data(), b);
        return b;
    }
}  // namespace crplan
