#pragma once
// The last motion verdicts of one thread (issue #27 point 2). OMPL's PathSimplifier asks the
// motion validator about the same motion again and again within one simplifyMax: reduceVertices
// tries the first-to-last shortcut every round, collapseCloseVertices the same closest pairs on
// each call (a sixth of the checks of an RRTConnect plan on the pipe, benchmarks/README.md). A
// verdict is a function of the two states, the validator, its motion model and its checker, so it is looked up by
// their exact bits instead of being certified again: the same answers, in the same order, without
// the work.
#include "crplan/core/ActuatorInterpolation.hpp"
#include "crplan/core/Kinematics.hpp"

#include <ompl/base/StateValidityChecker.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace crplan::detail
{
    class MotionMemo
    {
    public:
        /// Which of the motion validator's questions a verdict answers.
        enum class Question : std::uint8_t
        {
            Certified, ///< checkMotion(s1, s2): s2 valid and the motion certified
            Prefix     ///< checkMotion(s1, s2, lastValid): the certified prefix, 1 when it is whole
        };

        /// What checkMotion answered: valid, and for Prefix the fraction it gave on failure.
        struct Verdict
        {
            bool valid{false};
            double fraction{0.0};
        };

        /// The calling thread's memo for motions of validator `validator` (a number no other
        /// validator has) in the motion model `interpolation` (the space's, which may be changed)
        /// checked by `checker`: emptied first when it last held another's.
        static MotionMemo &forThread(std::uint64_t validator, ShapeInterpolation interpolation,
                                     const ompl::base::StateValidityCheckerPtr &checker);

        /// The verdict remembered for the motion from `a` to `b` (n sections each), if any.
        std::optional<Verdict> find(Question question, const SectionShape *a, const SectionShape *b,
                                    std::size_t n) const;
        void remember(Question question, const SectionShape *a, const SectionShape *b, std::size_t n,
                      Verdict verdict);

        static constexpr std::size_t kEntries = 256;

    private:
        struct Entry
        {
            bool used{false};
            Question question{Question::Certified};
            std::vector<SectionShape> key; ///< a then b
            Verdict verdict;
        };

        static std::size_t slot(Question question, const SectionShape *a, const SectionShape *b, std::size_t n);
        static bool matches(const Entry &entry, Question question, const SectionShape *a, const SectionShape *b,
                            std::size_t n);

        std::uint64_t validator_{0};
        ShapeInterpolation interpolation_{ShapeInterpolation::ActuatorLengths};
        /// Held weakly: its control block then outlives it, so a new checker is never taken for it.
        std::weak_ptr<ompl::base::StateValidityChecker> checker_;
        std::array<Entry, kEntries> entries_{};
    };
} // namespace crplan::detail
