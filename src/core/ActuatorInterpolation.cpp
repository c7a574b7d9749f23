#include "crplan/core/ActuatorInterpolation.hpp"

#include "crplan/core/BendingVector.hpp"
#include "crplan/core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace crplan
{
    const char *toString(ShapeInterpolation interpolation)
    {
        return interpolation == ShapeInterpolation::ActuatorLengths ? "actuator" : "bending";
    }

    ShapeInterpolation parseShapeInterpolation(const std::string &name, const std::string &where)
    {
        for (const ShapeInterpolation interpolation :
             {ShapeInterpolation::BendingVector, ShapeInterpolation::ActuatorLengths})
            if (name == toString(interpolation))
                return interpolation;
        throw InputError(where + ": unknown interpolation \"" + name + "\" (expected actuator or bending)");
    }

    SectionShape shapeFromActuatorLengths(const SectionParams &params, const std::array<double, 3> &lengths,
                                          double phiIfStraight)
    {
        const double s = (lengths[0] + lengths[1] + lengths[2]) / 3.0;
        // u_j = κ·f_j with f = (−sin φ, (√3/2)cos φ + ½ sin φ, ½ sin φ − (√3/2)cos φ) (jones-limits.md §1):
        // κ sin φ = −u_1 and κ cos φ = (u_2 − u_3)/√3.
        std::array<double, 3> u{};
        for (int j = 0; j < 3; ++j)
            u[j] = (lengths[j] / s - 1.0) / params.d;
        const Eigen::Vector2d bending((u[1] - u[2]) / std::sqrt(3.0), -u[0]);
        return fromBendingVector(s, bending, MotionMode::Spatial, phiIfStraight);
    }

    SectionShape interpolateActuatorLengths(const SectionParams &params, const SectionShape &from,
                                            const SectionShape &to, double t)
    {
        if (t <= 0.0)
            return from;
        if (t >= 1.0)
            return to;
        const JonesLimits limits(params);
        const auto a = limits.actuatorLengths(from);
        const auto b = limits.actuatorLengths(to);
        std::array<double, 3> lengths{};
        for (int j = 0; j < 3; ++j)
            lengths[j] = a[j] + t * (b[j] - a[j]);
        SectionShape shape = shapeFromActuatorLengths(params, lengths, t < 0.5 ? from.phi : to.phi);
        shape.s = std::clamp(shape.s, params.lMin, params.lMax);
        shape.kappa = std::min(shape.kappa, limits.kappaMax(shape.s, shape.phi));
        return shape;
    }

    SectionShape interpolateShape(const SectionParams &params, MotionMode motion, ShapeInterpolation interpolation,
                                  const SectionShape &from, const SectionShape &to, double t)
    {
        if (t <= 0.0)
            return from;
        if (t >= 1.0)
            return to;
        if (interpolation == ShapeInterpolation::BendingVector)
            return interpolateSection(from, to, t, motion);
        const SectionShape shape = interpolateActuatorLengths(params, from, to, t);
        if (motion != MotionMode::PlanarYZ)
            return shape;
        return fromBendingVector(shape.s, bendingVector(shape, motion), motion, from.phi);
    }
} // namespace crplan
