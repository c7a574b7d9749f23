#pragma once
// Teleoperation's collision guard (docs/teleoperation.md §9): a step is taken only when the whole
// continuous motion to it, under the scene's motion model, is certified within the Jones limits
// and clear of the margin (MotionCertifier, docs/motion-model.md §4), as the planners' motions are.
#include "crplan/core/MotionCertifier.hpp"
#include "crplan/teleop/TeleopController.hpp"

namespace crplan
{
    /// What `certifier` refers to must outlive the guard (a scene's: collision's sceneCertifier).
    class CertifiedStepGuard : public StepGuard
    {
    public:
        explicit CertifiedStepGuard(MotionCertifier certifier);

        bool accepts(const Shape &from, const Shape &to) const override;

    private:
        MotionCertifier certifier_;
    };
} // namespace crplan
