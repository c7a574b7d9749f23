#include "crplan/base/detail/MotionMemo.hpp"

#include <cstring>
#include <functional>
#include <string_view>

namespace crplan::detail
{
    static_assert(sizeof(SectionShape) == 3 * sizeof(double), "shapes compare and hash as their bytes");

    MotionMemo &MotionMemo::forThread(std::uint64_t validator, ShapeInterpolation interpolation,
                                      const ompl::base::StateValidityCheckerPtr &checker)
    {
        thread_local MotionMemo memo;
        const bool sameChecker = !memo.checker_.owner_before(checker) && !checker.owner_before(memo.checker_);
        if (memo.validator_ != validator || memo.interpolation_ != interpolation || !sameChecker)
        {
            for (Entry &entry : memo.entries_)
                entry.used = false;
            memo.validator_ = validator;
            memo.interpolation_ = interpolation;
            memo.checker_ = checker;
        }
        return memo;
    }

    std::size_t MotionMemo::slot(Question question, const SectionShape *a, const SectionShape *b, std::size_t n)
    {
        const std::size_t bytes = n * sizeof(SectionShape);
        const std::hash<std::string_view> hash;
        const std::size_t h = hash({reinterpret_cast<const char *>(a), bytes}) * 31 +
                              hash({reinterpret_cast<const char *>(b), bytes}) + std::size_t(question);
        return h % kEntries;
    }

    bool MotionMemo::matches(const Entry &entry, Question question, const SectionShape *a, const SectionShape *b,
                             std::size_t n)
    {
        // Bits, not values: -0.0 and 0.0 may certify differently through atan2.
        const std::size_t bytes = n * sizeof(SectionShape);
        return entry.used && entry.question == question && entry.key.size() == 2 * n &&
               std::memcmp(entry.key.data(), a, bytes) == 0 && std::memcmp(entry.key.data() + n, b, bytes) == 0;
    }

    std::optional<MotionMemo::Verdict> MotionMemo::find(Question question, const SectionShape *a, const SectionShape *b,
                                           std::size_t n) const
    {
        const Entry &entry = entries_[slot(question, a, b, n)];
        if (matches(entry, question, a, b, n))
            return entry.verdict;
        return std::nullopt;
    }

    void MotionMemo::remember(Question question, const SectionShape *a, const SectionShape *b, std::size_t n,
                              Verdict verdict)
    {
        Entry &entry = entries_[slot(question, a, b, n)];
        entry.used = true;
        entry.question = question;
        entry.key.assign(a, a + n);
        entry.key.insert(entry.key.end(), b, b + n);
        entry.verdict = verdict;
    }
} // namespace crplan::detail
