#pragma once
// The 3-D viewer (docs/viewer.md): a scene with its start, waypoints and goal and any planned paths
// as one self-contained HTML page (three.js inlined) to orbit, zoom and scrub through in a browser.
#include "crplan/scene/Scene.hpp"

#include <string>
#include <vector>

namespace crplan
{
    /// A path to show: the legend's label and the states, shapes of the scene's robot.
    struct ViewerPath
    {
        std::string label;
        std::vector<Shape> states;
    };

    /// The page, of at most bounds::viewerFrames frames (longer paths decimated, docs/viewer.md §2).
    /// InputError naming the path's label and state when a state does not have one shape per
    /// section, a value is not finite, s <= 0, kappa < 0 or an end-point is not finite.
    std::string viewerPage(const Scene &scene, const std::vector<ViewerPath> &paths);
} // namespace crplan
