#pragma once
// The teleoperation control loop's step (docs/teleoperation.md): selection, mode, the multi-section
// update of §6 (eq. 16-32), the Jones limits and an optional collision guard.
#include "crplan/core/JonesLimits.hpp"
#include "crplan/core/MotionMode.hpp"
#include "crplan/teleop/ControlInput.hpp"
#include "crplan/teleop/TeleopMode.hpp"

#include <array>
#include <optional>

namespace crplan
{
    struct TeleopSettings
    {
        StepSizes steps;
        /// Fraction of an active section's distance to the mean bend removed per tick at full
        /// deflection (docs/teleoperation.md §6); at most 0.5 so that the pull never overshoots.
        double pullGain{0.02};
        /// Largest change of a section's length per tick when the throttle moves (cm).
        double lengthStep{0.02};
        TeleopMode mode{TeleopMode::CoupledVelocity};
        /// The mode chosen by holding the mode button and pressing the hat in each direction
        /// (indexed by HatDirection − 1); none: that direction does nothing.
        std::array<std::optional<TeleopMode>, 8> hatModes{TeleopMode::CoupledVelocity,
                                                          std::nullopt,
                                                          TeleopMode::IndependentVelocity,
                                                          std::nullopt,
                                                          TeleopMode::Position,
                                                          std::nullopt,
                                                          std::nullopt,
                                                          std::nullopt};
    };

    /// Decides whether the arm may move from its shape to a commanded one (e.g. the whole motion
    /// clear of a scene: CertifiedStepGuard).
    class StepGuard
    {
    public:
        virtual ~StepGuard() = default;
        virtual bool accepts(const Shape &from, const Shape &to) const = 0;
    };

    struct TickResult
    {
        const Shape &shape;  ///< the commanded shape after this tick (valid until the next step)
        bool clamped{false}; ///< some section was brought back onto its limit surface
        bool refused{false}; ///< the guard refused the step: the shape is the previous one
    };

    /// Every shape it commands is within the Jones limits: lengths stay in [l_min, l_max] and a bend
    /// beyond κ_max(s, φ) is scaled back onto it along its own direction (same s and φ). A step the
    /// guard refuses leaves the arm where it was (selection and mode changes still take effect).
    class TeleopController
    {
    public:
        /// InputError unless `start` has one shape per section, all within the limits, and the
        /// settings are usable.
        TeleopController(Robot robot, MotionMode motion, Shape start, TeleopSettings settings = {},
                         const StepGuard *guard = nullptr);

        TickResult step(const ControlInput &input);

        const Shape &shape() const { return shape_; }
        TeleopMode mode() const { return mode_; }
        ActiveSections active() const { return active_; }
        const Robot &robot() const { return robot_; }

    private:
        void updateSelection(const ControlInput &input);
        bool command(const ControlInput &input, Shape &candidate) const;

        Robot robot_;
        std::vector<JonesLimits> limits_;
        MotionMode motion_;
        TeleopSettings settings_;
        const StepGuard *guard_;
        Shape shape_;
        Shape candidate_;
        TeleopMode mode_;
        ActiveSections active_;
        ControlInput previous_;
    };
} // namespace crplan
