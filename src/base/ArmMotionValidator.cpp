#include "crplan/base/ArmMotionValidator.hpp"

#include "crplan/core/Error.hpp"

#include <ompl/base/ScopedState.h>

#include <cmath>
#include <queue>

namespace crplan
{
    MotionResolution MotionResolution::fractionOfExtent(double fraction)
    {
        return {true, fraction};
    }

    MotionResolution MotionResolution::maxStep(double step)
    {
        return {false, step};
    }

    double MotionResolution::step(const ompl::base::StateSpace &space) const
    {
        if (!std::isfinite(value_) || value_ <= 0.0 || (fraction_ && value_ > 1.0))
            throw InputError(std::string("motion resolution: ") + (fraction_ ? "fraction of extent" : "max step") +
                             " = " + std::to_string(value_) + (fraction_ ? " must be in (0, 1]" : " must be > 0"));
        return fraction_ ? value_ * space.getMaximumExtent() : value_;
    }

    ArmMotionValidator::ArmMotionValidator(const ompl::base::SpaceInformationPtr &si, MotionResolution resolution)
        : ompl::base::MotionValidator(si)
        , step_(resolution.step(*si->getStateSpace()))
    {
    }

    unsigned ArmMotionValidator::steps(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const double d = si_->distance(s1, s2);
        return std::max(1u, unsigned(std::ceil(d / step_)));
    }

    bool ArmMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        if (!si_->isValid(s2))
            return false;
        const unsigned n = steps(s1, s2);
        if (n < 2)
            return true;
        ompl::base::ScopedState<> test(si_->getStateSpace());
        // Breadth-first bisection of the inner indices 1 … n−1: each checked once, coarse first.
        std::queue<std::pair<unsigned, unsigned>> ranges;
        ranges.emplace(1, n - 1);
        bool valid = true;
        while (valid && !ranges.empty())
        {
            const auto [lo, hi] = ranges.front();
            ranges.pop();
            const unsigned mid = (lo + hi) / 2;
            si_->getStateSpace()->interpolate(s1, s2, double(mid) / n, test.get());
            valid = si_->isValid(test.get());
            if (lo < mid)
                ranges.emplace(lo, mid - 1);
            if (mid < hi)
                ranges.emplace(mid + 1, hi);
        }
        return valid;
    }

    bool ArmMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                         std::pair<ompl::base::State *, double> &lastValid) const
    {
        const unsigned n = steps(s1, s2);
        ompl::base::ScopedState<> test(si_->getStateSpace());
        unsigned i = 1;
        for (; i <= n; ++i)
        {
            if (i < n)
                si_->getStateSpace()->interpolate(s1, s2, double(i) / n, test.get());
            if (!si_->isValid(i < n ? test.get() : s2))
                break;
        }
        if (i > n)
            return true;
        lastValid.second = double(i - 1) / n;
        if (lastValid.first != nullptr)
            si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        return false;
    }
} // namespace crplan
