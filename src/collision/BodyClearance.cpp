#include "crplan/collision/BodyClearance.hpp"

#include "crplan/collision/PointObstacleDistance.hpp"

namespace crplan
{
    std::optional<BodyContact> findBodyContact(const Robot &robot, const std::vector<Obstacle> &obstacles,
                                               const Shape &shape, double margin, const BackboneSampler &sampler)
    {
        const Backbone backbone = sampler.sample(robot, shape);
        for (std::size_t k = 0; k < backbone.points.size(); ++k)
        {
            const double clearance = robot.section(backbone.section[k]).radius + margin;
            for (std::size_t i = 0; i < obstacles.size(); ++i)
                if (!isClear(obstacles[i], backbone.points[k], clearance))
                    return BodyContact{i, k, backbone.section[k]};
        }
        return std::nullopt;
    }
} // namespace crplan
