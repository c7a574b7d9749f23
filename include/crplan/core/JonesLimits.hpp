#pragma once
// Actuator lengths and the Jones actuator-length limits of one section (docs/jones-limits.md, eq. 51-53).
#include "crplan/core/Kinematics.hpp"
#include "crplan/core/Robot.hpp"

#include <array>
#include <string>
#include <vector>

namespace crplan
{
    /// Why a section is outside its limits (first reason found).
    enum class LimitViolation
    {
        None,
        NonFinite,         ///< s, κ or φ is NaN or infinite
        NegativeCurvature,
        LengthBelowMin,    ///< s < l_min
        LengthAboveMax,    ///< s > l_max
        CurvatureAboveMax  ///< κ > κ_max(s, φ): an actuator leaves [l_min, l_max]
    };

    const char *toString(LimitViolation violation);

    struct SectionLimitReport
    {
        bool within{false};
        LimitViolation violation{LimitViolation::NonFinite};
        double kappaMax{0.0};
        std::array<double, 3> actuatorLengths{};
        std::string describe() const;  ///< "within limits" or the reason with its numbers
    };

    class JonesLimits
    {
    public:
        explicit JonesLimits(const SectionParams &params) : p_(params) {}

        /// f = (−sin φ, sin(π/3 + φ), −cos(π/6 + φ)): actuator offsets per unit κ·d (eq. 51-53).
        static std::array<double, 3> actuatorFactors(double phi);
        static std::array<double, 3> actuatorFactors(double cosPhi, double sinPhi);

        /// l_j = s·(1 + κ·d·f_j).
        std::array<double, 3> actuatorLengths(const SectionShape &shape) const;

        /// Largest κ keeping every actuator within [l_min, l_max] at (s, φ); 0 outside
        /// [l_min, l_max]. Equal to docs/jones-limits.md's piecewise form (the switch is where both bounds meet).
        double kappaMax(double s, double phi) const;

        /// max over s and φ of κ_max, in closed form: 2·(l_max − l_min) / (d·(2·l_min + l_max)),
        /// reached where one actuator is at l_max and the other two at l_min.
        double kappaBound() const;

        bool contains(const SectionShape &shape) const;
        /// The same with cos φ and sin φ taken from `bend` (as the IK returns it) instead of computed.
        bool contains(const SectionShape &shape, const SectionBend &bend) const;
        SectionLimitReport report(const SectionShape &shape) const;

        const SectionParams &params() const { return p_; }

    private:
        double kappaMax(double s, const std::array<double, 3> &factors) const;
        bool contains(const SectionShape &shape, const std::array<double, 3> &factors) const;

        SectionParams p_;
    };

    /// All sections within limits.
    bool withinLimits(const Robot &robot, const SectionShape *shape);
    /// One report per section; InputError unless one shape per section is given.
    std::vector<SectionLimitReport> limitReport(const Robot &robot, const Shape &shape);
}  // namespace crplan
