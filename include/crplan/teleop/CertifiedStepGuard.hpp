#pragma once
// Teleoperation's collision guard (docs/teleoperation.md §9): a step is taken only when the whole
// continuous motion to it, under the scene's motion model, is certified within the Jones limits
// and clear of the margin (MotionCertifier, docs/motion-model.md §4), as the planners' motions are.
#include "crplan/core/MotionCertifier.hpp"
#include "crplan/teleop/TeleopController.hpp"

namespace crplan
{
    /// `robot` must outlive the guard; `excess` measures one shape (e.g. CollisionWorld::marginExcess).
    class CertifiedStepGuard : public StepGuard
    {
    public:
        CertifiedStepGuard(const Robot &robot, MotionMode motion, ShapeInterpolation interpolation,
                           unsigned samplesPerSection, ShapeExcess excess);

        bool accepts(const Shape &from, const Shape &to) const override;

    private:
        MotionCertifier certifier_;
    };
} // namespace crplan
