#include "crplan/teleop/TeleopController.hpp"

#include "crplan/core/BendingVector.hpp"
#include "crplan/core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace crplan
{
    namespace
    {
        void checkSettings(const TeleopSettings &settings)
        {
            const StepSizes &steps = settings.steps;
            if (!(steps.delta >= 0.0 && steps.deltaKappa >= 0.0 && steps.deltaPhi >= 0.0))
                throw InputError("teleop settings: step sizes delta, delta_kappa, delta_phi must be >= 0");
            if (!(settings.pullGain >= 0.0 && settings.pullGain <= 0.5))
                throw InputError("teleop settings: pull gain " + std::to_string(settings.pullGain) +
                                 " must be in [0, 0.5]");
            if (!(settings.lengthStep >= 0.0))
                throw InputError("teleop settings: length step must be >= 0");
        }

        /// s moved towards `target` by at most `step`.
        double approach(double s, double target, double step)
        {
            return s + std::clamp(target - s, -step, step);
        }
    } // namespace

    TeleopController::TeleopController(Robot robot, MotionMode motion, Shape start, TeleopSettings settings,
                                       const StepGuard *guard)
        : robot_(std::move(robot))
        , motion_(motion)
        , settings_(settings)
        , guard_(guard)
        , shape_(std::move(start))
        , mode_(settings.mode)
    {
        robot_.expectOnePerSection(shape_.size(), "teleop: start shape");
        checkSettings(settings_);
        for (std::size_t i = 0; i < robot_.size(); ++i)
        {
            limits_.emplace_back(robot_.section(i));
            const SectionLimitReport report = limits_.back().report(shape_[i]);
            if (!report.within)
                throw InputError("teleop: start shape of section " + std::to_string(i + 1) + ": " + report.describe());
        }
        candidate_ = shape_;
    }

    void TeleopController::updateSelection(const ControlInput &input)
    {
        for (std::size_t b = 0; b < input.selection.size(); ++b)
            if (input.selection[b] && !previous_.selection[b])
                active_ = select(active_, static_cast<SelectionButton>(b), robot_.size());
        const bool hatPressed = input.hat != HatDirection::Centred && input.hat != previous_.hat;
        if (input.modeHeld && hatPressed)
            if (const auto chosen = settings_.hatModes[static_cast<std::size_t>(input.hat) - 1])
                mode_ = *chosen;
    }

    bool TeleopController::command(const ControlInput &input, Shape &candidate) const
    {
        const std::size_t first = active_.first, count = active_.count;
        for (std::size_t i = first; i < first + count; ++i)
            if (input.throttle)
            {
                const SectionParams &p = robot_.section(i);
                candidate[i].s =
                    approach(shape_[i].s, p.lMin + *input.throttle * (p.lMax - p.lMin), settings_.lengthStep);
            }

        // The velocity modes act only while the stick is deflected (§6 step 4); position mode
        // always commands the stick's bend.
        const double deflection = std::min(input.stick.norm(), 1.0);
        if (deflection > 0.0 || mode_ == TeleopMode::Position)
        {
            Eigen::Vector2d mean = Eigen::Vector2d::Zero();
            for (std::size_t i = first; i < first + count; ++i)
                mean += bendingVector(shape_[i], motion_);
            mean /= double(count);
            const auto meanKappaMax = [&](double phi)
            {
                double sum = 0.0;
                for (std::size_t i = first; i < first + count; ++i)
                    sum += limits_[i].kappaMax(candidate[i].s, phi);
                return sum / double(count);
            };
            const Bend current = Bend::fromVector(mean, shape_[first].phi);
            const Bend commanded = applyMode(mode_, current, input.stick, settings_.steps, meanKappaMax);
            const Eigen::Vector2d shift = commanded.vector() - current.vector();
            const double averageBound = meanKappaMax(commanded.phi);
            for (std::size_t i = first; i < first + count; ++i)
            {
                // Pull towards the mean, faster for sections that bend less far (§6 step 3).
                const double bound = limits_[i].kappaMax(candidate[i].s, commanded.phi);
                const double weight = averageBound + bound > 0.0 ? 2.0 * averageBound / (averageBound + bound) : 1.0;
                const Eigen::Vector2d own = bendingVector(shape_[i], motion_);
                const Eigen::Vector2d bend = own + shift + deflection * settings_.pullGain * weight * (mean - own);
                candidate[i] = fromBendingVector(candidate[i].s, bend, motion_, commanded.phi);
            }
        }

        bool clamped = false;
        for (std::size_t i = first; i < first + count; ++i)
        {
            const SectionParams &p = robot_.section(i);
            candidate[i].s = std::clamp(candidate[i].s, p.lMin, p.lMax);
            const double bound = limits_[i].kappaMax(candidate[i].s, candidate[i].phi);
            if (candidate[i].kappa > bound)
            {
                candidate[i].kappa = bound;
                clamped = true;
            }
        }
        return clamped;
    }

    TickResult TeleopController::step(const ControlInput &input)
    {
        updateSelection(input);
        candidate_ = shape_;
        const bool clamped = command(input, candidate_);
        previous_ = input;
        const bool refused = guard_ && !guard_->accepts(shape_, candidate_);
        if (!refused)
            std::swap(shape_, candidate_);
        return {shape_, clamped, refused};
    }
} // namespace crplan
