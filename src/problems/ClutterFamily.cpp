// Spheres, boxes and capsules strewn through the arm's reach.
#include "crplan/problems/detail/ProblemDraw.hpp"

namespace crplan::detail
{
    bool drawClutter(ProblemDraw &draw)
    {
        ProblemRandom &random = draw.random();
        const double reach = draw.robot().reach();
        const Shape start = draw.randomShape(0.2), goal = draw.randomShape(0.9);
        if ((draw.endpoints(goal).back() - draw.endpoints(start).back()).norm() < 0.5 * reach ||
            !draw.setStartGoal(start, goal))
            return false;
        const int count = int(draw.parameter("count"));
        const double smallest = draw.parameter("size_min"), largest = draw.parameter("size_max");
        for (int i = 0; i < count; ++i)
            for (int attempt = 0; attempt < 30; ++attempt)
            {
                const Eigen::Vector3d centre(random.uniform(-reach, reach), random.uniform(-reach, reach),
                                             random.uniform(0.0, 1.1 * reach));
                const double size = random.uniform(smallest, largest);
                const std::string name = "clutter" + std::to_string(i + 1);
                std::string obstacle;
                switch (random.integer(0, 2))
                {
                case 0:
                    obstacle = sphereText(name, centre, size);
                    break;
                case 1:
                {
                    const Eigen::Vector3d edges(random.uniform(smallest, largest), random.uniform(smallest, largest),
                                                random.uniform(smallest, largest));
                    const Eigen::Vector3d rpy(random.uniform(-M_PI, M_PI), random.uniform(-M_PI, M_PI),
                                              random.uniform(-M_PI, M_PI));
                    obstacle = boxText(name, centre, 2.0 * edges, rpy);
                    break;
                }
                default:
                {
                    const Eigen::Vector3d half = random.uniform(smallest, 2.0 * largest) * random.unitVector();
                    obstacle = capsuleText(name, centre - half, centre + half, 0.5 * size);
                }
                }
                if (draw.tryAdd(obstacle))
                    break;
            }
        // Too crowded a reach leaves fewer: at least half the count, or this draw is rejected.
        return 2 * draw.obstacleCount() >= std::size_t(count);
    }
} // namespace crplan::detail
