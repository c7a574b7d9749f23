#include "crplan/BackboneSampler.hpp"

#include "crplan/Error.hpp"
#include "crplan/HotLoop.hpp"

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

    namespace
    {
        /// Where sampleLanes writes sample j ≥ 1 of lane l: a batch's lanes, or one section's chain.
        struct BatchOutput
        {
            SampleBatch &batch;
            double &operator()(int r, std::size_t j, std::size_t l) const { return batch.coordinate(r, j)[l]; }
        };
        struct ChainOutput
        {
            Eigen::Vector3d *samples;
            double &operator()(int r, std::size_t j, std::size_t) const { return samples[j - 1][r]; }
        };

        /// The samples of `lanes` sections from one base frame; every loop runs over the lanes.
        template <class Output>
        inline __attribute__((always_inline)) void sampleLanes(unsigned m, const SectionShape *shapes,
                                                               const SectionBend *bends, std::size_t lanes,
                                                               double deadLength, const Frame &frame, Output out)
        {
            // Consecutive arc samples (eq. 33 at t = j/m) are joined by chords of length
            // 2·sin(δ/2)/κ = (s/m)·sinc(δ/2), δ = θ/m, pointing (j − ½)·δ away from the base
            // tangent within the bending plane: one sincos of δ/2 and one rotation per step instead
            // of trigonometry per sample, and no division by κ.
            constexpr std::size_t L = SampleBatch::kMaxLanes;
            const Eigen::Matrix3d &R = frame.R;
            // Per lane: the step's rotation, the unit bending direction, the chord towards the bend
            // and along the base tangent, and the two chains' running angle and point.
            double cosStep[L], sinStep[L], bend[3][L], toBend[3][L], along[3][L];
            double c[L], s[L], cMid[L], sMid[L], p[3][L], q[3][L];
            for (std::size_t l = 0; l < lanes; ++l)
            {
                const SectionShape &sh = shapes[l];
                const SectionBend &b = bends[l];
                const double half = 0.5 * sh.theta() / m;
                const double sinHalf = std::sin(half), cosHalf = std::cos(half);
                const double chord = sh.s / m * (std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0 : sinHalf / half);
                cosStep[l] = 1.0 - 2.0 * sinHalf * sinHalf;
                sinStep[l] = 2.0 * sinHalf * cosHalf;
                for (int r = 0; r < 3; ++r)
                {
                    bend[r][l] = b.cosPhi * R(r, 0) + b.sinPhi * R(r, 1);
                    toBend[r][l] = chord * bend[r][l];
                    along[r][l] = chord * R(r, 2);
                    p[r][l] = frame.p[r];
                    q[r][l] = 0.0;
                }
                c[l] = cosHalf;
                s[l] = sinHalf;
                // The middle chord is at θ/2 + δ/2 (the bend gives θ/2).
                cMid[l] = b.cosHalf * cosHalf - b.sinHalf * sinHalf;
                sMid[l] = b.sinHalf * cosHalf + b.cosHalf * sinHalf;
            }
            const auto step = [&](double(*point)[L], double *cs, double *sn, std::size_t j)
            {
                for (int r = 0; r < 3; ++r)
                    for (std::size_t l = 0; l < lanes; ++l)
                    {
                        point[r][l] += sn[l] * toBend[r][l] + cs[l] * along[r][l];
                        out(r, j, l) = point[r][l];
                    }
                for (std::size_t l = 0; l < lanes; ++l)
                {
                    const double next = cs[l] * cosStep[l] - sn[l] * sinStep[l];
                    sn[l] = sn[l] * cosStep[l] + cs[l] * sinStep[l];
                    cs[l] = next;
                }
            };
            // For even m two independent chains, from the base and from the middle chord, run side
            // by side; the second is offset by the middle point after.
            const unsigned split = m % 2 == 0 ? m / 2 : m;
            for (unsigned j = 0; j < split; ++j)
            {
                step(p, c, s, j + 1);
                if (split < m)
                    step(q, cMid, sMid, split + j + 1);
            }
            for (unsigned j = split; j < m; ++j)
                for (int r = 0; r < 3; ++r)
                    for (std::size_t l = 0; l < lanes; ++l)
                        out(r, j + 1, l) += p[r][l];
            // The dead length along the end tangent, cos θ·t + sin θ·b (eq. 37's last column).
            for (int r = 0; r < 3; ++r)
                for (std::size_t l = 0; l < lanes; ++l)
                {
                    const SectionBend &b = bends[l];
                    const double sinTheta = 2.0 * b.sinHalf * b.cosHalf, cosTheta = 1.0 - 2.0 * b.sinHalf * b.sinHalf;
                    const double endTangent = sinTheta * bend[r][l] + cosTheta * R(r, 2);
                    const double arcEnd = out(r, m, l);
                    out(r, m + 1, l) = arcEnd + 0.5 * deadLength * endTangent;
                    out(r, m + 2, l) = arcEnd + deadLength * endTangent;
                }
        }
    } // namespace

    void BackboneSampler::sampleSectionAt(const SectionShape &shape, const SectionBend &bend, double deadLength,
                                          const Frame &frame, Eigen::Vector3d *out) const
    {
        sampleLanes(m_, &shape, &bend, 1, deadLength, frame, ChainOutput{out});
    }

    CRPLAN_HOT_LOOP void BackboneSampler::sampleSections(const SectionShape *shapes, const SectionBend *bends,
                                                         std::size_t lanes, double deadLength, const Frame &frame,
                                                         SampleBatch &out) const
    {
        out.setLanes(lanes);
        for (int r = 0; r < 3; ++r)
            std::fill_n(out.coordinate(r, 0), lanes, frame.p[r]);
        sampleLanes(m_, shapes, bends, lanes, deadLength, frame, BatchOutput{out});
    }

    Backbone BackboneSampler::sample(const Robot &robot, const Shape &shape) const
    {
        robot.expectOnePerSection(shape.size(), "backbone sampler: section shapes");
        Backbone b;
        sample(robot, shape.data(), b);
        return b;
    }
}  // namespace crplan
