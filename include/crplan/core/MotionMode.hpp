#pragma once
// How the sections of an arm may bend (docs/kinematics.md §1).

namespace crplan
{
    /// Spatial: any bending plane. PlanarYZ: only the base frame's YZ plane (φ = ±π/2), as in the
    /// thesis' planar experiments (docs/experiment.md).
    enum class MotionMode
    {
        Spatial,
        PlanarYZ
    };
}  // namespace crplan
