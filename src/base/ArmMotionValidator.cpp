#include "crplan/base/ArmMotionValidator.hpp"

#include "crplan/base/ArmValidityChecker.hpp"
#include "crplan/base/ShapeStateSpace.hpp"

#include <ompl/base/ScopedState.h>

namespace crplan
{
    ArmMotionValidator::ArmMotionValidator(const ompl::base::SpaceInformationPtr &si, CertificationSettings settings)
        : ompl::base::MotionValidator(si)
        , space_(requireShapeStateSpace(*si->getStateSpace(), "arm motion validator"))
        , settings_(settings)
    {
    }

    MotionCertifier ArmMotionValidator::certifier() const
    {
        // Looked up per call: benchmarks put a counting checker in after set-up.
        const ArmValidityChecker &checker = requireArmValidityChecker(*si_, "arm motion validator");
        ShapeExcess excess = [this, &checker, state = ompl::base::ScopedState<>(si_->getStateSpace())](
                                 const SectionShape *shape, double enough) mutable
        {
            space_.fromShape(shape, state.get());
            return checker.marginExcess(state.get(), enough);
        };
        return {space_.robot(), space_.motionMode(), space_.interpolation(),
                checker.world().options().samplesPerSection, std::move(excess), settings_};
    }

    bool ArmMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        // No sampled pre-check: certification examines the motion coarse first, so a contact
        // ends it about as early, and a valid motion is not checked twice (benchmarks/README.md).
        if (!si_->isValid(s2))
            return false;
        const Shape a = space_.toShape(s1), b = space_.toShape(s2);
        return certifier().certifies(a.data(), b.data());
    }

    bool ArmMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                         std::pair<ompl::base::State *, double> &lastValid) const
    {
        const Shape a = space_.toShape(s1), b = space_.toShape(s2);
        const double prefix = certifier().certifiedPrefix(a.data(), b.data());
        if (prefix >= 1.0 && si_->isValid(s2))
            return true;
        lastValid.second = prefix < 1.0 ? prefix : 0.0; // 1 with s2 refused: only at the margin, by rounding
        if (lastValid.first != nullptr)
            space_.interpolate(s1, s2, lastValid.second, lastValid.first);
        return false;
    }
} // namespace crplan
