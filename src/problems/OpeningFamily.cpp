// A plate between the base and the goal with a square hole where the goal's body passes it: box
// walls around the gap, the tip must go through.
#include "crplan/problems/detail/ProblemDraw.hpp"

#include <cmath>

namespace crplan::detail
{
    bool drawOpening(ProblemDraw &draw)
    {
        ProblemRandom &random = draw.random();
        const double reach = draw.robot().reach();
        const Shape start = draw.randomShape(0.15), goal = draw.randomShape(0.9);
        const Eigen::Vector3d tip = draw.endpoints(goal).back();
        const double out = std::hypot(tip.x(), tip.y());
        if (out < 0.55 * reach || !draw.setStartGoal(start, goal))
            return false;
        // The plate's frame: x away from the base through the tip, y across, z up.
        const double yaw = std::atan2(tip.y(), tip.x());
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const double at = out * random.uniform(0.45, 0.75);
        // Where the goal's backbone crosses the plate's plane: it must cross once.
        const std::vector<Eigen::Vector3d> body = draw.backbone(goal);
        std::vector<Eigen::Vector3d> crossings;
        for (std::size_t k = 1; k < body.size(); ++k)
        {
            const Eigen::Vector3d a = turn.transpose() * body[k - 1], b = turn.transpose() * body[k];
            if ((a.x() - at) * (b.x() - at) <= 0.0 && a.x() != b.x())
                crossings.push_back(a + (at - a.x()) / (b.x() - a.x()) * (b - a));
        }
        if (crossings.size() != 1)
            return false;
        const double hole = draw.parameter("hole"), thick = draw.parameter("thickness"), plate = draw.parameter("plate");
        const Eigen::Vector3d centre =
            crossings[0] + Eigen::Vector3d(0.0, random.uniform(-0.15, 0.15) * hole, random.uniform(-0.15, 0.15) * hole);
        const double rim = 0.5 * (plate - hole), offset = 0.5 * (hole + rim);
        const auto place = [&](const std::string &name, const Eigen::Vector3d &shift, const Eigen::Vector3d &size)
        { return draw.tryAdd(boxText(name, turn * (centre + shift), size, {0.0, 0.0, yaw})); };
        return place("plate_top", {0.0, 0.0, offset}, {thick, plate, rim}) &&
               place("plate_bottom", {0.0, 0.0, -offset}, {thick, plate, rim}) &&
               place("plate_left", {0.0, offset, 0.0}, {thick, rim, hole}) &&
               place("plate_right", {0.0, -offset, 0.0}, {thick, rim, hole});
    }
} // namespace crplan::detail
