// The thesis' family: cylinders across the way from the start's tip to the goal's.
#include "crplan/problems/detail/ProblemDraw.hpp"

namespace crplan::detail
{
    bool drawPipes(ProblemDraw &draw)
    {
        ProblemRandom &random = draw.random();
        const double reach = draw.robot().reach();
        const Shape start = draw.randomShape(0.2), goal = draw.randomShape(0.9);
        const Eigen::Vector3d from = draw.endpoints(start).back(), to = draw.endpoints(goal).back();
        // A goal next to the start leaves no way to cross.
        if ((to - from).norm() < 0.5 * reach || !draw.setStartGoal(start, goal))
            return false;
        const Eigen::Vector3d way = (to - from).normalized();
        const int pipes = random.integer(int(draw.parameter("pipes_min")), int(draw.parameter("pipes_max")));
        for (int i = 0; i < pipes; ++i)
        {
            bool placed = false;
            for (int attempt = 0; attempt < 50 && !placed; ++attempt)
            {
                const Eigen::Vector3d centre =
                    from + random.uniform(0.3, 0.7) * (to - from) + 0.15 * reach * random.unitVector();
                Eigen::Vector3d axis = random.unitVector();
                axis -= axis.dot(way) * way; // across the way
                if (axis.norm() < 0.2)
                    continue;
                const double radius = random.uniform(draw.parameter("radius_min"), draw.parameter("radius_max"));
                placed = draw.tryAdd(cylinderText("pipe" + std::to_string(i + 1), centre, axis.normalized(), radius,
                                                  2.5 * reach));
            }
            if (!placed)
                return false;
        }
        return true;
    }
} // namespace crplan::detail
