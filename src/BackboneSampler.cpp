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

    void BackboneSampler::sample(const Robot &robot, const SectionShape *shape, Backbone &out,
                                 const SectionBend *bends) const
    {
        const std::size_t total = 1 + robot.size() * pointsPerSection();
        out.points.resize(total);
        out.section.resize(total);
        Frame frame{robot.base().rotation(), robot.base().translation()};
        out.points[0] = frame.p;
        out.section[0] = 0;
        for (std::size_t i = 0, k = 1; i < robot.size(); ++i, k += pointsPerSection())
        {
            sampleSection(shape[i], bends ? bends[i] : sectionBend(shape[i]), robot.section(i).dead_length, frame,
                          &out.points[k]);
            std::fill_n(out.section.begin() + std::ptrdiff_t(k), pointsPerSection(), unsigned(i));
        }
    }

    void BackboneSampler::sampleSection(const SectionShape &shape, double deadLength, Frame &frame,
                                        Eigen::Vector3d *out) const
    {
        sampleSection(shape, sectionBend(shape), deadLength, frame, out);
    }

    void BackboneSampler::sampleSection(const SectionShape &shape, const SectionBend &bend, double deadLength,
                                        Frame &frame, Eigen::Vector3d *out) const
    {
        sampleSectionAt(shape, bend, deadLength, frame, out);
        frame.R = frame.R * sectionRotation(bend);
        frame.p = out[m_ + 1];
    }

    void BackboneSampler::sampleSectionAt(const SectionShape &sh, const SectionBend &bend, double deadLength,
                                          const Frame &frame, Eigen::Vector3d *out) const
    {
        // Consecutive arc samples (eq. 33 at t = j/m) are joined by chords of length
        // 2·sin(δ/2)/κ = (s/m)·sinc(δ/2), δ = θ/m, pointing (j − ½)·δ away from the base
        // tangent within the bending plane: one sincos of δ/2 and one rotation per step instead of
        // trigonometry per sample, and no division by κ.
        const double half = 0.5 * sh.theta() / m_;
        const double sinHalf = std::sin(half), cosHalf = std::cos(half);
        const double chord = sh.s / m_ * (std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0 : sinHalf / half);
        const double cosStep = 1.0 - 2.0 * sinHalf * sinHalf, sinStep = 2.0 * sinHalf * cosHalf;
        const Eigen::Vector3d bending = bend.cosPhi * frame.R.col(0) + bend.sinPhi * frame.R.col(1);
        const Eigen::Vector3d toBend = chord * bending, along = chord * frame.R.col(2);
        const auto rotate = [&](double &c, double &s)
        {
            const double next = c * cosStep - s * sinStep;
            s = s * cosStep + c * sinStep;
            c = next;
        };
        // For even m two independent chains, from the base and from the middle chord (at θ/2 + δ/2,
        // the bend giving θ/2), run side by side; the second is offset by the middle point after.
        const unsigned split = m_ % 2 == 0 ? m_ / 2 : m_;
        double c = cosHalf, s = sinHalf;
        double cMid = bend.cosHalf * cosHalf - bend.sinHalf * sinHalf;
        double sMid = bend.sinHalf * cosHalf + bend.cosHalf * sinHalf;
        Eigen::Vector3d p = frame.p, q = Eigen::Vector3d::Zero();
        for (unsigned j = 0; j < split; ++j)
        {
            p += s * toBend + c * along;
            out[j] = p;
            rotate(c, s);
            if (split < m_)
            {
                q += sMid * toBend + cMid * along;
                out[split + j] = q;
                rotate(cMid, sMid);
            }
        }
        for (unsigned j = split; j < m_; ++j)
            out[j] += p;
        // The dead length along the end tangent, cos θ·t + sin θ·b (eq. 37's last column).
        const double sinTheta = 2.0 * bend.sinHalf * bend.cosHalf, cosTheta = 1.0 - 2.0 * bend.sinHalf * bend.sinHalf;
        const Eigen::Vector3d endTangent = sinTheta * bending + cosTheta * frame.R.col(2);
        out[m_] = out[m_ - 1] + 0.5 * deadLength * endTangent;
        out[m_ + 1] = out[m_ - 1] + deadLength * endTangent;
    }

    Backbone BackboneSampler::sample(const Robot &robot, const Shape &shape) const
    {
        robot.expectOnePerSection(shape.size(), "backbone sampler: section shapes");
        Backbone b;
        sample(robot, shape.data(), b);
        return b;
    }
}  // namespace crplan
