#include "crplan/core/ConservativeAdvancement.hpp"

#include <deque>
#include <optional>
#include <vector>

namespace crplan
{
    namespace
    {
        /// A stretch [from, to] of the motion with the excesses at its ends.
        struct Stretch
        {
            double from, atFrom, to, atTo;

            double displacement(double rate) const { return rate * (to - from); }
            double middle() const { return 0.5 * (from + to); }
            /// Two-sided conservative advancement: a point of the body within the margin at some t
            /// needs rate·(t − from) ≥ atFrom and rate·(to − t) ≥ atTo.
            bool certified(double rate, double slack) const
            {
                return atFrom > 0.0 && atTo > 0.0 && atFrom + atTo > displacement(rate) + slack;
            }
            /// Both ends within `resolution` of the margin: halving goes on only while one end has
            /// room, which bounds the depth by log2(rate / resolution) (docs/motion-model.md §4).
            bool grazes(double resolution) const { return atFrom < resolution && atTo < resolution; }
        };

        /// The excess at the middle of `s`, a stretch that is not certified, asked for enough to
        /// certify both halves whatever their other ends hold; none where halving must stop (the
        /// stretch grazes the margin, or the motion's evaluations are spent).
        std::optional<double> middleExcess(const Stretch &s, double rate, const MarginExcess &excess,
                                           const CertificationSettings &settings, std::size_t &evaluations)
        {
            if (s.grazes(settings.resolution) || ++evaluations > settings.maxEvaluations)
                return std::nullopt;
            return excess(s.middle(), settings.enough(0.5 * s.displacement(rate)));
        }
    } // namespace

    bool certifyMotion(double rate, double start, double end, const MarginExcess &excess,
                       const CertificationSettings &settings)
    {
        if (!(start > 0.0 && end > 0.0))
            return false;
        std::deque<Stretch> open{{0.0, start, 1.0, end}};
        std::size_t evaluations = 0;
        while (!open.empty())
        {
            const Stretch s = open.front();
            open.pop_front();
            if (s.certified(rate, settings.slack))
                continue;
            const std::optional<double> middle = middleExcess(s, rate, excess, settings, evaluations);
            if (!middle || !(*middle > 0.0))
                return false;
            const double t = s.middle();
            open.push_back({s.from, s.atFrom, t, *middle});
            open.push_back({t, *middle, s.to, s.atTo});
        }
        return true;
    }

    double certifiedPrefix(double rate, double start, double end, const MarginExcess &excess,
                           const CertificationSettings &settings)
    {
        if (!(start > 0.0))
            return 0.0;
        // Depth first, left half on top: stretches come off in order, so every stretch before the
        // current one is certified and its start is a valid configuration.
        std::vector<Stretch> open{{0.0, start, 1.0, end}};
        std::size_t evaluations = 0;
        while (!open.empty())
        {
            const Stretch s = open.back();
            open.pop_back();
            if (s.certified(rate, settings.slack))
                continue;
            const std::optional<double> middle = middleExcess(s, rate, excess, settings, evaluations);
            if (!middle)
                return s.from;
            const double t = s.middle();
            if (*middle > 0.0)
                open.push_back({t, *middle, s.to, s.atTo});
            open.push_back({s.from, s.atFrom, t, *middle});
        }
        return 1.0;
    }
} // namespace crplan
