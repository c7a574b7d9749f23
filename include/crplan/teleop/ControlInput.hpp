#pragma once
// One control tick's input to the teleoperation controller, and how a joystick's raw readings map
// to it (docs/teleoperation.md §1-2, §8).
#include "crplan/teleop/SectionSelection.hpp"
#include "crplan/teleop/StickNormalisation.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <vector>

namespace crplan
{
    /// The hat switch's eight directions, clockwise from up, after Centred.
    enum class HatDirection
    {
        Centred,
        Up,
        UpRight,
        Right,
        DownRight,
        Down,
        DownLeft,
        Left,
        UpLeft
    };

    const char *toString(HatDirection direction);

    /// A hat read as SDL reports it: bits up = 1, right = 2, down = 4, left = 8. Opposite bits
    /// together (a broken switch) cancel.
    HatDirection hatFromBits(int bits);

    struct ControlInput
    {
        Eigen::Vector2d stick{Eigen::Vector2d::Zero()}; ///< normalised (eq. 1) and mounted (eq. 3-4)
        std::optional<double> throttle;                 ///< eq. 2, in [0, 1]; none: lengths are held
        std::array<bool, 4> selection{};                ///< held, indexed by SelectionButton
        bool modeHeld{false};                           ///< the mode button (with the hat: mode selection)
        HatDirection hat{HatDirection::Centred};
    };

    /// A joystick's state at one tick as the device reports it (raw axis values, SDL's hat bits).
    struct RawTick
    {
        std::vector<double> axes;
        std::vector<bool> buttons;
        int hatBits{0};
    };

    /// Which axes and buttons mean what, with each axis' calibration and the mounting.
    struct InputMapping
    {
        int stickX{0};
        int stickY{1};
        int throttle{-1}; ///< axis index, or −1 for none
        AxisCalibration xCalibration{0.0, 65535.0, 2000.0};
        AxisCalibration yCalibration{0.0, 65535.0, 2000.0};
        ThrottleCalibration throttleCalibration{-32768.0, 32767.0};
        Mounting mounting;
        /// Button indices of BaseUp, BaseDown, Grow, Shrink (SelectionButton's order).
        std::array<int, 4> selectionButtons{0, 1, 2, 3};
        int modeButton{4};

        /// InputError naming the missing axis or button when `tick` has too few of them.
        ControlInput map(const RawTick &tick) const;
        /// How many axes and buttons a tick needs for this mapping.
        std::size_t axesNeeded() const;
        std::size_t buttonsNeeded() const;
    };
} // namespace crplan
