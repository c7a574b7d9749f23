#pragma once
// The motion model (docs/motion-model.md §1): how the arm moves between two shapes. Shapes from
// actuator lengths, and the interpolation that moves every actuator linearly (what the hardware
// executes, within the Jones limits whenever both ends are) or the bending vector linearly.
#include "crplan/core/JonesLimits.hpp"
#include "crplan/core/MotionMode.hpp"

#include <array>
#include <string>

namespace crplan
{
    /// How a shape moves between two others (docs/motion-model.md §1).
    enum class ShapeInterpolation
    {
        BendingVector,  ///< s and (κ cos φ, κ sin φ) linear (docs/path-measures.md)
        ActuatorLengths ///< every actuator length linear: within the limits between valid ends; the default
    };

    /// "bending" or "actuator".
    const char *toString(ShapeInterpolation interpolation);
    /// The inverse of toString; InputError naming `where` and the value otherwise.
    ShapeInterpolation parseShapeInterpolation(const std::string &name, const std::string &where);

    /// The shape whose actuators have lengths `lengths` (the inverse of JonesLimits::actuatorLengths):
    /// s is their mean and the bending vector follows from their offsets. A straight result takes
    /// φ = `phiIfStraight`.
    SectionShape shapeFromActuatorLengths(const SectionParams &params, const std::array<double, 3> &lengths,
                                          double phiIfStraight);

    /// The shape at fraction t of the way from `from` to `to` with every actuator length moving
    /// linearly. The actuator lengths within [l_min, l_max] form a box, so when both ends are within
    /// the limits every intermediate shape is too; s and κ are capped onto the limits to remove the
    /// rounding of the inverse. t = 0 and t = 1 give the ends themselves.
    SectionShape interpolateActuatorLengths(const SectionParams &params, const SectionShape &from,
                                            const SectionShape &to, double t);

    /// The one motion model: section shape at fraction t of the way from `from` to `to` as the arm
    /// moves under `interpolation` (the planners' motions, trajectories, teleoperation and the viewer
    /// all move through this). Bending vector: interpolateSection (BendingVector.hpp). Actuator lengths:
    /// interpolateActuatorLengths, projected onto the plane in planar motion. t ≤ 0 and t ≥ 1 give the
    /// ends themselves, bit for bit.
    SectionShape interpolateShape(const SectionParams &params, MotionMode motion, ShapeInterpolation interpolation,
                                  const SectionShape &from, const SectionShape &to, double t);
} // namespace crplan
