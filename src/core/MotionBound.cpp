#include "crplan/core/MotionBound.hpp"

#include "crplan/core/BendingVector.hpp"
#include "crplan/core/JonesLimits.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace crplan
{
    namespace
    {
        /// Bounds over t ∈ [0, 1] of one section's rates (docs/motion-model.md §3): |ds/dt|,
        /// |db/dt| (b the bending vector), and the largest s and |b| on the way.
        struct SectionRates
        {
            double sRate, bendRate, longest, bend;
        };

        SectionRates bendingRates(const SectionShape &from, const SectionShape &to, MotionMode motion)
        {
            // s and b linear: constant rates, and |b| is convex along the way.
            const Eigen::Vector2d a = bendingVector(from, motion), b = bendingVector(to, motion);
            return {std::abs(to.s - from.s), (b - a).norm(), std::max(from.s, to.s), std::max(a.norm(), b.norm())};
        }

        /// N·l: the bending vector times s·d of actuator lengths l (docs/motion-model.md §3).
        Eigen::Vector2d lengthsToBend(const std::array<double, 3> &l)
        {
            return {(l[1] - l[2]) / std::sqrt(3.0), (l[1] + l[2] - 2.0 * l[0]) / 3.0};
        }

        SectionRates actuatorRates(const SectionParams &params, const SectionShape &from, const SectionShape &to)
        {
            // l linear, s = mean(l) linear, b = N·l / (s·d): db/dt = (N·Δl − b·d·Δs) / (s·d).
            const JonesLimits limits(params);
            const auto la = limits.actuatorLengths(from), lb = limits.actuatorLengths(to);
            std::array<double, 3> dl{};
            for (int j = 0; j < 3; ++j)
                dl[j] = lb[j] - la[j];
            const double sa = (la[0] + la[1] + la[2]) / 3.0, sb = (lb[0] + lb[1] + lb[2]) / 3.0;
            const double shortest = std::min(sa, sb), ds = std::abs(sb - sa);
            const double bend = std::min(limits.kappaBound(), std::max(lengthsToBend(la).norm(), lengthsToBend(lb).norm()) /
                                                                  (params.d * shortest));
            const double bendRate = lengthsToBend(dl).norm() / (params.d * shortest) + bend * ds / shortest;
            return {ds, bendRate, std::max(sa, sb), bend};
        }

        /// The actuator length l_j(t) = s(t)·(1 + d·u_j(t)) of the bending-vector motion: s and
        /// u_j = f_j·b are linear in t, so l_j is the quadratic c0 + c1·t + c2·t².
        bool quadraticWithin(double s0, double ds, double u0, double du, double d, double lo, double hi)
        {
            const double c1 = ds * (1.0 + d * u0) + s0 * d * du, c2 = ds * d * du;
            if (c2 == 0.0)
                return true; // linear: the ends decide
            const double vertex = -c1 / (2.0 * c2);
            if (!(vertex > 0.0 && vertex < 1.0))
                return true;
            const double value = s0 * (1.0 + d * u0) + vertex * (c1 + vertex * c2);
            return value >= lo && value <= hi;
        }

        /// u_j per unit of the bending vector (κ f_j of JonesLimits::actuatorFactors, linear in b).
        std::array<double, 3> actuatorOffsets(const Eigen::Vector2d &b)
        {
            const double root3Half = 0.5 * std::sqrt(3.0);
            return {-b.y(), root3Half * b.x() + 0.5 * b.y(), 0.5 * b.y() - root3Half * b.x()};
        }
    } // namespace

    MotionBound::MotionBound(const Robot &robot, MotionMode motion, ShapeInterpolation interpolation,
                             const SectionShape *from, const SectionShape *to, unsigned samplesPerSection)
    {
        const std::size_t n = robot.size();
        std::vector<SectionRates> rates(n);
        for (std::size_t i = 0; i < n; ++i)
            rates[i] = interpolation == ShapeInterpolation::BendingVector
                           ? bendingRates(from[i], to[i], motion)
                           : actuatorRates(robot.section(i), from[i], to[i]);
        // Lever of section i's tip rotation: its dead length and everything after it, at its longest.
        double lever = 0.0;
        const double m = double(samplesPerSection);
        for (std::size_t k = n; k-- > 0;)
        {
            const SectionRates &r = rates[k];
            lever += robot.section(k).deadLength;
            const double tipSpeed = r.sRate + 0.5 * r.longest * r.longest * r.bendRate;
            const double turnRate = r.sRate * r.bend + r.longest * r.bendRate;
            pointRate_ += tipSpeed + turnRate * lever;
            lever += r.longest;
            const double chord = r.longest / m;
            sagittaRate_ = std::max(sagittaRate_, 0.125 * chord * chord * r.bendRate + 0.25 * r.bend * chord / m * r.sRate);
        }
        // The bound is computed in floating point: a relative allowance keeps it an upper bound.
        constexpr double allowance = 1.0 + 1e-9;
        pointRate_ *= allowance;
        sagittaRate_ *= allowance;
    }

    bool limitsHoldAlong(const Robot &robot, MotionMode motion, ShapeInterpolation interpolation,
                         const SectionShape *from, const SectionShape *to)
    {
        if (interpolation == ShapeInterpolation::ActuatorLengths)
            return true;
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            const SectionParams &p = robot.section(i);
            const auto ua = actuatorOffsets(bendingVector(from[i], motion));
            const auto ub = actuatorOffsets(bendingVector(to[i], motion));
            for (int j = 0; j < 3; ++j)
                if (!quadraticWithin(from[i].s, to[i].s - from[i].s, ua[j], ub[j] - ua[j], p.d, p.lMin, p.lMax))
                    return false;
        }
        return true;
    }
} // namespace crplan
