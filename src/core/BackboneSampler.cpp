#include "crplan/core/BackboneSampler.hpp"
#include "crplan/core/detail/SampleBatch.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/core/detail/HotLoop.hpp"
#include "crplan/core/detail/Lanes.hpp"
#include "crplan/core/detail/VectorMath.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace crplan
{
    double arcChordSagitta(const SectionShape &shape, unsigned samplesPerSection)
    {
        const double step = shape.s / samplesPerSection, curvature = std::abs(shape.kappa);
        const double quarter = 0.25 * curvature * step; // κΔσ/4
        // Past a whole turn per chord every point of the circle is within its diameter of the chord.
        if (quarter >= 0.5 * M_PI)
            return 2.0 / curvature;
        // 2·sin²(x)/κ = (Δσ/2)·sin(x)·sinc(x), x = κΔσ/4: no division by a small κ.
        const double sinc = std::abs(quarter) < 1e-4 ? 1.0 - quarter * quarter / 6.0 : std::sin(quarter) / quarter;
        return 0.5 * step * std::sin(quarter) * sinc;
    }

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
            sampleSection(shape[i], bends ? bends[i] : sectionBend(shape[i]), robot.section(i).deadLength, frame,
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
        /// Where sampleLanes writes sample j ≥ 1 of its lanes: one section's chain (T = double),
        /// or four lanes of a batch from `lane` on (T = Lanes4).
        struct ChainOutput
        {
            Eigen::Vector3d *samples;
            double load(int r, std::size_t j) const { return samples[j - 1][r]; }
            void store(int r, std::size_t j, double v) const { samples[j - 1][r] = v; }
        };
        struct BatchOutput
        {
            SampleBatch &batch;
            std::size_t lane;
            Lanes4 load(int r, std::size_t j) const { return loadLanes(batch.coordinate(r, j) + lane); }
            void store(int r, std::size_t j, const Lanes4 &v) const { storeLanes(batch.coordinate(r, j) + lane, v); }
        };

        template <class T>
        constexpr unsigned width = sizeof(T) / sizeof(double);

        /// T with every lane f(lane).
        template <class T, class F>
        inline T lanesFrom(const F &f)
        {
            double v[width<T>];
            for (unsigned k = 0; k < width<T>; ++k)
                v[k] = f(k);
            T out;
            std::memcpy(&out, v, sizeof out);
            return out;
        }

        /// The samples of width<T> sections from one base frame: lane k is shapes[k] with
        /// bends[k] for k < `count`; the lanes after repeat the last of them.
        template <class T, class Output>
        inline __attribute__((always_inline)) void sampleLanes(unsigned m, const SectionShape *shapes,
                                                               const SectionBend *bends, unsigned count,
                                                               double deadLength, const Frame &frame,
                                                               const Output &out)
        {
            const auto lane = [&](unsigned k) { return std::min(k, count - 1); };
            // Consecutive arc samples (eq. 33 at t = j/m) are joined by chords of length
            // 2·sin(δ/2)/κ = (s/m)·sinc(δ/2), δ = θ/m, pointing (j − ½)·δ away from the base
            // tangent within the bending plane: one sincos of δ/2 and one rotation per step instead
            // of trigonometry per sample, and no division by κ.
            // δ/2 per lane, four at a time for the vector sine and cosine (a single section's
            // repeated in the unused lanes).
            double halves[4], sines[4], cosines[4], chords[width<T>];
            for (unsigned k = 0; k < 4; ++k)
                halves[k] = 0.5 * shapes[lane(k)].theta() / m;
            sincos4(halves, sines, cosines);
            for (unsigned k = 0; k < width<T>; ++k)
            {
                const double half = halves[k];
                chords[k] = shapes[lane(k)].s / m * (std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0 : sines[k] / half);
            }
            const T sinHalf = lanesFrom<T>([&](unsigned k) { return sines[k]; });
            const T cosHalf = lanesFrom<T>([&](unsigned k) { return cosines[k]; });
            const T chord = lanesFrom<T>([&](unsigned k) { return chords[k]; });
            const T cosPhi = lanesFrom<T>([&](unsigned k) { return bends[lane(k)].cosPhi; });
            const T sinPhi = lanesFrom<T>([&](unsigned k) { return bends[lane(k)].sinPhi; });
            const T arcSinHalf = lanesFrom<T>([&](unsigned k) { return bends[lane(k)].sinHalf; });
            const T arcCosHalf = lanesFrom<T>([&](unsigned k) { return bends[lane(k)].cosHalf; });
            const T cosStep = 1.0 - 2.0 * sinHalf * sinHalf, sinStep = 2.0 * sinHalf * cosHalf;
            const Eigen::Matrix3d &R = frame.R;
            // The unit bending direction, the chord towards it and along the base tangent.
            T bend[3], toBend[3], along[3], p[3], q[3];
            for (int r = 0; r < 3; ++r)
            {
                bend[r] = cosPhi * R(r, 0) + sinPhi * R(r, 1);
                toBend[r] = chord * bend[r];
                along[r] = chord * R(r, 2);
                p[r] = lanesFrom<T>([&](unsigned) { return frame.p[r]; });
                q[r] = T{};
            }
            const auto step = [&](T *point, T &cs, T &sn, std::size_t j)
            {
                for (int r = 0; r < 3; ++r)
                {
                    point[r] += sn * toBend[r] + cs * along[r];
                    out.store(r, j, point[r]);
                }
                const T next = cs * cosStep - sn * sinStep;
                sn = sn * cosStep + cs * sinStep;
                cs = next;
            };
            // For even m two independent chains, from the base and from the middle chord (at
            // θ/2 + δ/2, the bend giving θ/2), run side by side; the second is offset by the middle
            // point after.
            const unsigned split = m % 2 == 0 ? m / 2 : m;
            T c = cosHalf, s = sinHalf;
            T cMid = arcCosHalf * cosHalf - arcSinHalf * sinHalf;
            T sMid = arcSinHalf * cosHalf + arcCosHalf * sinHalf;
            for (unsigned j = 0; j < split; ++j)
            {
                step(p, c, s, j + 1);
                if (split < m)
                    step(q, cMid, sMid, split + j + 1);
            }
            for (unsigned j = split; j < m; ++j)
                for (int r = 0; r < 3; ++r)
                    out.store(r, j + 1, out.load(r, j + 1) + p[r]);
            // The dead length along the end tangent, cos θ·t + sin θ·b (eq. 37's last column).
            const T sinTheta = 2.0 * arcSinHalf * arcCosHalf, cosTheta = 1.0 - 2.0 * arcSinHalf * arcSinHalf;
            for (int r = 0; r < 3; ++r)
            {
                const T endTangent = sinTheta * bend[r] + cosTheta * R(r, 2);
                const T arcEnd = out.load(r, m);
                out.store(r, m + 1, arcEnd + 0.5 * deadLength * endTangent);
                out.store(r, m + 2, arcEnd + deadLength * endTangent);
            }
        }
    } // namespace

    void BackboneSampler::sampleSectionAt(const SectionShape &shape, const SectionBend &bend, double deadLength,
                                          const Frame &frame, Eigen::Vector3d *out) const
    {
        sampleLanes<double>(m_, &shape, &bend, 1, deadLength, frame, ChainOutput{out});
    }

    CRPLAN_HOT_LOOP void BackboneSampler::sampleSections(const SectionShape *shapes, const SectionBend *bends,
                                                         std::size_t lanes, double deadLength, const Frame &frame,
                                                         SampleBatch &out) const
    {
        // Whole blocks of four lanes; the lanes past `lanes` repeat the last section.
        out.setLanes(lanes);
        out.setArcSegments(m_);
        const std::size_t padded = out.paddedLanes();
        for (std::size_t l = 0; l < padded; ++l)
            out.setSagitta(l, arcChordSagitta(shapes[std::min(l, lanes - 1)], m_));
        for (int r = 0; r < 3; ++r)
            std::fill_n(out.coordinate(r, 0), padded, frame.p[r]);
        for (std::size_t l = 0; l < padded; l += kLanes4)
            sampleLanes<Lanes4>(m_, shapes + l, bends + l, unsigned(std::min<std::size_t>(kLanes4, lanes - l)),
                                deadLength, frame, BatchOutput{out, l});
    }

    Backbone BackboneSampler::sample(const Robot &robot, const Shape &shape) const
    {
        robot.expectOnePerSection(shape.size(), "backbone sampler: section shapes");
        Backbone b;
        sample(robot, shape.data(), b);
        return b;
    }
}  // namespace crplan
