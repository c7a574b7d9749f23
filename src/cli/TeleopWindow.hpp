#pragma once
// The live window of `crplan teleop` (docs/teleoperation.md §10): the scene and the arm in the
// yz and xz views side by side (render's cairo pictures), with an overlay of the mode, the active
// sections and limit or clearance warnings. Only built with SDL2 (CRPLAN_HAVE_SDL2).
#include "crplan/render/SceneProjection.hpp"
#include "crplan/scene/Scene.hpp"

#include <memory>
#include <string>

namespace crplan::cli
{
    class TeleopWindow
    {
    public:
        /// InputError when SDL cannot open a window (no display: use --headless).
        TeleopWindow(const Scene &scene, int width, int height);
        ~TeleopWindow();
        TeleopWindow(const TeleopWindow &) = delete;
        TeleopWindow &operator=(const TeleopWindow &) = delete;

        /// Draws `shape` with the overlay's lines (the first in red when `warning`) and shows it.
        void show(const Shape &shape, const std::string &overlay, bool warning);
        /// Writes what the window shows now, read back from its renderer, as a PNG.
        void saveScreenshot(const std::string &path) const;
        /// The user closed the window.
        bool closeRequested();

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
} // namespace crplan::cli
