#include "crplan/core/JonesLimits.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace crplan
{
    const char *toString(LimitViolation violation)
    {
        switch (violation)
        {
            case LimitViolation::None:
                return "within limits";
            case LimitViolation::NonFinite:
                return "shape is not finite";
            case LimitViolation::NegativeCurvature:
                return "curvature is negative";
            case LimitViolation::LengthBelowMin:
                return "arc length below l_min";
            case LimitViolation::LengthAboveMax:
                return "arc length above l_max";
            case LimitViolation::CurvatureAboveMax:
                return "curvature above kappa_max (an actuator leaves [l_min, l_max])";
        }
        return "unknown";
    }

    std::string SectionLimitReport::describe() const
    {
        if (within)
            return toString(violation);
        std::ostringstream out;
        out << toString(violation) << " (kappa_max = " << kappaMax << ", actuator lengths " << actuatorLengths[0]
            << ", " << actuatorLengths[1] << ", " << actuatorLengths[2] << ")";
        return out.str();
    }

    std::array<double, 3> JonesLimits::actuatorFactors(double phi)
    {
        return actuatorFactors(std::cos(phi), std::sin(phi));
    }

    std::array<double, 3> JonesLimits::actuatorFactors(double cosPhi, double sinPhi)
    {
        // sin(π/3 + φ) and −cos(π/6 + φ) by the angle-sum formulas.
        const double root3Half = 0.5 * std::sqrt(3.0);
        return {-sinPhi, root3Half * cosPhi + 0.5 * sinPhi, 0.5 * sinPhi - root3Half * cosPhi};
    }

    std::array<double, 3> JonesLimits::actuatorLengths(const SectionShape &shape) const
    {
        const auto f = actuatorFactors(shape.phi);
        std::array<double, 3> l{};
        for (int j = 0; j < 3; ++j)
            l[j] = shape.s * (1.0 + shape.kappa * p_.d * f[j]);
        return l;
    }

    double JonesLimits::kappaMax(double s, double phi) const
    {
        return kappaMax(s, actuatorFactors(phi));
    }

    double JonesLimits::kappaMax(double s, const std::array<double, 3> &f) const
    {
        if (!(s >= p_.lMin && s <= p_.lMax))
            return 0.0;
        // The longest actuator reaches l_max at (l_max − s)/(s·d·f_max), the shortest reaches
        // l_min at (l_min − s)/(s·d·f_min); κ_max is the smaller one (docs/jones-limits.md's two branches).
        const double fMax = std::max({f[0], f[1], f[2]});
        const double fMin = std::min({f[0], f[1], f[2]});
        const double byLong = (p_.lMax - s) / (s * p_.d * fMax);
        const double byShort = (p_.lMin - s) / (s * p_.d * fMin);
        return std::min(byLong, byShort);
    }

    double JonesLimits::kappaBound() const
    {
        return 2.0 * (p_.lMax - p_.lMin) / (p_.d * (2.0 * p_.lMin + p_.lMax));
    }

    SectionLimitReport JonesLimits::report(const SectionShape &shape) const
    {
        SectionLimitReport r;
        if (!std::isfinite(shape.s) || !std::isfinite(shape.kappa) || !std::isfinite(shape.phi))
            return r;
        r.kappaMax = kappaMax(shape.s, shape.phi);
        r.actuatorLengths = actuatorLengths(shape);
        if (shape.kappa < 0.0)
            r.violation = LimitViolation::NegativeCurvature;
        else if (shape.s < p_.lMin)
            r.violation = LimitViolation::LengthBelowMin;
        else if (shape.s > p_.lMax)
            r.violation = LimitViolation::LengthAboveMax;
        else if (shape.kappa > r.kappaMax)
            r.violation = LimitViolation::CurvatureAboveMax;
        else
            r.violation = LimitViolation::None;
        r.within = r.violation == LimitViolation::None;
        return r;
    }

    bool JonesLimits::contains(const SectionShape &shape) const
    {
        return contains(shape, actuatorFactors(shape.phi));
    }

    bool JonesLimits::contains(const SectionShape &shape, const SectionBend &bend) const
    {
        return contains(shape, actuatorFactors(bend.cosPhi, bend.sinPhi));
    }

    bool JonesLimits::contains(const SectionShape &shape, const std::array<double, 3> &factors) const
    {
        // NaN fails every comparison below, so non-finite shapes are rejected too.
        return shape.kappa >= 0.0 && shape.s >= p_.lMin && shape.s <= p_.lMax &&
               shape.kappa <= kappaMax(shape.s, factors) && std::isfinite(shape.phi);
    }

    bool withinLimits(const Robot &robot, const SectionShape *shape)
    {
        for (std::size_t i = 0; i < robot.size(); ++i)
            if (!JonesLimits(robot.section(i)).contains(shape[i]))
                return false;
        return true;
    }

    std::vector<SectionLimitReport> limitReport(const Robot &robot, const Shape &shape)
    {
        robot.expectOnePerSection(shape.size(), "limit report: section shapes");
        std::vector<SectionLimitReport> out;
        out.reserve(robot.size());
        for (std::size_t i = 0; i < robot.size(); ++i)
            out.push_back(JonesLimits(robot.section(i)).report(shape[i]));
        return out;
    }
}  // namespace crplan
