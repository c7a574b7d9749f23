#include "crplan/base/ArmMotionValidator.hpp"

#include "crplan/base/ArmValidityChecker.hpp"
#include "crplan/base/ShapeStateSpace.hpp"
#include "crplan/base/detail/MotionMemo.hpp"

#include <ompl/base/ScopedState.h>

#include <atomic>

namespace crplan
{
    namespace
    {
        std::uint64_t nextSerial()
        {
            static std::atomic<std::uint64_t> serial{0};
            return ++serial;
        }
    } // namespace

    ArmMotionValidator::ArmMotionValidator(const ompl::base::SpaceInformationPtr &si, CertificationSettings settings,
                                           bool remember)
        : ompl::base::MotionValidator(si)
        , space_(requireShapeStateSpace(*si->getStateSpace(), "arm motion validator"))
        , settings_(settings)
        , remember_(remember)
        , serial_(nextSerial())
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
        using Memo = detail::MotionMemo;
        const Shape a = space_.toShape(s1), b = space_.toShape(s2);
        Memo *memo = remember_ ? &Memo::forThread(serial_, space_.interpolation(), si_->getStateValidityChecker()) : nullptr;
        if (memo != nullptr)
            if (const auto verdict = memo->find(Memo::Question::Certified, a.data(), b.data(), a.size()))
                return verdict->valid;
        // No sampled pre-check: certification examines the motion coarse first, so a contact
        // ends it about as early, and a valid motion is not checked twice (benchmarks/README.md).
        const bool valid = si_->isValid(s2) && certifier().certifies(a.data(), b.data());
        if (memo != nullptr)
            memo->remember(Memo::Question::Certified, a.data(), b.data(), a.size(), {valid, 0.0});
        return valid;
    }

    bool ArmMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                         std::pair<ompl::base::State *, double> &lastValid) const
    {
        using Memo = detail::MotionMemo;
        const Shape a = space_.toShape(s1), b = space_.toShape(s2);
        Memo *memo = remember_ ? &Memo::forThread(serial_, space_.interpolation(), si_->getStateValidityChecker()) : nullptr;
        std::optional<Memo::Verdict> verdict;
        if (memo != nullptr)
            verdict = memo->find(Memo::Question::Prefix, a.data(), b.data(), a.size());
        if (!verdict)
        {
            const double prefix = certifier().certifiedPrefix(a.data(), b.data());
            // 1 with s2 refused: only at the margin, by rounding
            verdict = prefix >= 1.0 && si_->isValid(s2) ? Memo::Verdict{true, 1.0}
                                                        : Memo::Verdict{false, prefix < 1.0 ? prefix : 0.0};
            if (memo != nullptr)
                memo->remember(Memo::Question::Prefix, a.data(), b.data(), a.size(), *verdict);
        }
        if (verdict->valid)
            return true;
        lastValid.second = verdict->fraction;
        if (lastValid.first != nullptr)
            space_.interpolate(s1, s2, lastValid.second, lastValid.first);
        return false;
    }
} // namespace crplan
