// A cabinet facing the arm, its open side toward the base, the goal's tip inside one compartment.
#include "crplan/problems/detail/ProblemDraw.hpp"

#include <cmath>

namespace crplan::detail
{
    bool drawShelf(ProblemDraw &draw)
    {
        ProblemRandom &random = draw.random();
        const double reach = draw.robot().reach();
        const Shape start = draw.randomShape(0.15), goal = draw.randomShape(0.8);
        const Eigen::Vector3d tip = draw.endpoints(goal).back();
        const double out = std::hypot(tip.x(), tip.y());
        if (out < 0.45 * reach || tip.z() < 0.0 || !draw.setStartGoal(start, goal))
            return false;
        const int rows = int(draw.parameter("rows"));
        const double width = draw.parameter("width"), height = draw.parameter("height"),
                     depth = draw.parameter("depth"), board = draw.parameter("board");
        // The cabinet's frame: x away from the base through the tip, y across, z up.
        const double yaw = std::atan2(tip.y(), tip.x());
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const double front = out - random.uniform(0.3, 0.7) * depth, across = random.uniform(-0.3, 0.3) * width;
        const int row = random.integer(0, rows - 1);
        const double bottom = tip.z() - board - row * (height + board) - random.uniform(0.3, 0.7) * height;
        const double total = rows * height + (rows + 1) * board;
        const auto place = [&](const std::string &name, const Eigen::Vector3d &centre, const Eigen::Vector3d &size)
        { return draw.tryAdd(boxText(name, turn * centre, size, {0.0, 0.0, yaw})); };
        if (!place("back", {front + depth + 0.5 * board, across, bottom + 0.5 * total}, {board, width + 2 * board, total}))
            return false;
        for (int side = -1; side <= 1; side += 2)
            if (!place(side < 0 ? "right" : "left", {front + 0.5 * depth, across + side * 0.5 * (width + board), bottom + 0.5 * total},
                       {depth, board, total}))
                return false;
        for (int k = 0; k <= rows; ++k)
            if (!place("board" + std::to_string(k), {front + 0.5 * depth, across, bottom + k * (height + board) + 0.5 * board},
                       {depth, width, board}))
                return false;
        return true;
    }
} // namespace crplan::detail
