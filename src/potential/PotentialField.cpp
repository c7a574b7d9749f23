#include "crplan/potential/PotentialField.hpp"
#include "crplan/core/ConfigurationDistances.hpp"

#include "crplan/core/Error.hpp"

#include <cmath>
#include <limits>

namespace crplan
{
    PotentialWeights thesisReferenceWeights()
    {
        return {std::cos(M_PI / 16), 0.0, std::sin(M_PI / 16)};
    }

    PotentialField::PotentialField(const Robot &robot, Points goal, const ObstaclePotential &obstacle,
                                   PotentialSettings settings, unsigned samplesPerSection)
        : robot_(robot)
        , goal_(std::move(goal))
        , obstacle_(obstacle)
        , settings_(settings)
        , sampler_(samplesPerSection)
    {
        if (goal_.size() != robot.size())
            throw InputError("potential field: goal has " + std::to_string(goal_.size()) + " end-points, robot has " +
                             std::to_string(robot.size()) + " sections");
        if (settings.k <= 0 || settings.k % 2 != 0)
            throw InputError("joint-limit exponent k = " + std::to_string(settings.k) +
                             " must be a positive even integer (eq. 55)");
        const auto &w = settings.weights;
        if (!std::isfinite(w.alpha) || !std::isfinite(w.beta) || !std::isfinite(w.lambda) || w.alpha < 0.0 ||
            w.beta < 0.0 || w.lambda < 0.0)
            throw InputError("potential weights must be finite and >= 0");
    }

    void PotentialField::evaluate(const SectionShape *previous, Candidate &out) const
    {
        constexpr double inf = std::numeric_limits<double>::infinity();
        out.shape.resize(robot_.size());
        out.attractive = attractivePotential(out.xyz.data(), goal_.data(), goal_.size(), settings_.attractive);
        out.limit = out.obstacle = out.total = inf;
        out.valid = false;
        // The bends the IK reads off the end-points serve the limits and the body, as in the
        // prefix tree (PrefixTreeEvaluator.hpp), which gives the same values to the bit.
        thread_local std::vector<SectionBend> bends;
        bends.resize(robot_.size());
        if (inverseKinematics(robot_, out.xyz.data(), out.shape.data(), nullptr, previous, ikOptions(),
                              bends.data()) != IkFailure::None)
            return;
        const double limit = limitPotential(robot_, out.shape.data(), settings_.k, bends.data());
        if (!std::isfinite(limit))
            return;
        thread_local Backbone backbone;
        sampler_.sample(robot_, out.shape.data(), backbone, bends.data());
        const double obstacle = obstacle_.evaluate(out.shape.data(), backbone);
        if (!std::isfinite(obstacle))
            return;
        out.limit = limit;
        out.obstacle = obstacle;
        out.valid = true;
    }

    IkOptions PotentialField::ikOptions() const
    {
        IkOptions options;
        options.variant = settings_.ik;
        return options;
    }

    void PotentialField::score(std::vector<Candidate> &candidates) const
    {
        // Only valid candidates take part in the min/max of eq. 58-60 (their terms are finite).
        PotentialRange attractive, limit, obstacle;
        for (const Candidate &c : candidates)
            if (c.valid)
            {
                attractive.include(c.attractive);
                limit.include(c.limit);
                obstacle.include(c.obstacle);
            }
        const auto &w = settings_.weights;
        for (Candidate &c : candidates)
            c.total = c.valid ? w.alpha * attractive.normalised(c.attractive) + w.beta * limit.normalised(c.limit) +
                                    w.lambda * obstacle.normalised(c.obstacle)
                              : std::numeric_limits<double>::infinity();
    }

    double PotentialField::goalDistance(const Points &xyz) const
    {
        return endpointDistanceSum(xyz.data(), goal_.data(), goal_.size());
    }
} // namespace crplan
