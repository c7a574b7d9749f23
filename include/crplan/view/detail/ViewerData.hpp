#pragma once
// What a viewer page shows, as the JSON its script reads (docs/viewer.md "Page data"): obstacles in
// world coordinates, and every configuration (start, waypoints, goal, path states) with its body,
// end-points, actuator lengths, κ/κ_max and clearance, all computed here so that the page does no
// kinematics of its own.
#include "crplan/view/ViewerPage.hpp"

#include <nlohmann/json.hpp>

namespace crplan::view::detail
{
    nlohmann::json viewerData(const Scene &scene, const std::vector<ViewerPath> &paths);
} // namespace crplan::view::detail
