#pragma once
// OMPL motion validity for the arm, certified rather than sampled (docs/motion-model.md §4): a motion
// (the space's interpolate(), the scene's motion model) is valid only if the whole continuous motion
// stays within the Jones limits and clear of every obstacle by more than the safety margin
// (MotionCertifier, with the SpaceInformation's ArmValidityChecker measuring the clearances).
#include "crplan/core/MotionCertifier.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <cstdint>

namespace crplan
{
    class ShapeStateSpace;

    /// Thread-safe: what is kept between calls is per thread (the last verdicts, MotionMemo). OMPL's
    /// valid/invalid motion counters are left at 0 (plain integers: updating them from several
    /// threads would be a data race). Needs a ShapeStateSpace and, when checking, an
    /// ArmValidityChecker on the SpaceInformation (InputError otherwise).
    class ArmMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /// `remember`: answer a motion asked about again (same states, bit for bit, same checker)
        /// from the thread's last verdicts instead of certifying it again (detail/MotionMemo.hpp).
        explicit ArmMotionValidator(const ompl::base::SpaceInformationPtr &si, CertificationSettings settings = {},
                                    bool remember = true);

        /// s2 valid and the motion certified (MotionCertifier::certifies): stretches are examined
        /// coarse first, so the invalid motions a planner mostly asks about end early.
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        /// The same, certifying from s1 on: on failure lastValid.second is the fraction t* of the
        /// longest certified prefix (0: s1; the motion up to it is valid, and so is its state) and
        /// lastValid.first, when given, receives that state.
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        const CertificationSettings &settings() const { return settings_; }

    private:
        /// A certifier measuring through the SpaceInformation's current ArmValidityChecker.
        MotionCertifier certifier() const;

        const ShapeStateSpace &space_;
        CertificationSettings settings_;
        bool remember_;
        std::uint64_t serial_; ///< this validator among all: the key of its verdicts
    };
} // namespace crplan
