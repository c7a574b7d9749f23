#include "crplan/collision/FieldClearances.hpp"

#include "crplan/collision/detail/PrimitiveObstacle.hpp"
#include "crplan/core/detail/SampleBatch.hpp"

#include <algorithm>

namespace crplan
{
    FieldClearances::FieldClearances(const CollisionWorld &world, const DistanceFieldOptions &options)
        : fields_(world.obstacleCount())
        , builds_(world.obstacleCount())
    {
        for (std::size_t o = 0; o < world.obstacleCount(); ++o)
        {
            const Obstacle &obstacle = world.obstacles()[o];
            if (!hasDistanceField(obstacle.type))
            {
                primitives_.push_back(std::make_unique<PrimitiveObstacle>(obstacle, o));
                continue;
            }
            builds_[o] = buildDistanceField(obstacle, world.robot(), options);
            fields_[o] = std::make_unique<const DistanceField>(std::move(builds_[o].field));
            builds_[o].field = {}; // held once, in fields_
        }
    }

    FieldClearances::~FieldClearances() = default;

    double FieldClearances::errorBound() const
    {
        double bound = 0.0;
        for (const auto &f : fields_)
            if (f && f->cellCount() > 0)
                bound = std::max(bound, f->errorBound());
        return bound;
    }

    void FieldClearances::lowerObstacleClearances(const SampleBatch &batch, double radius, double *out) const
    {
        const std::size_t perLane = obstacleCount();
        for (const auto &primitive : primitives_)
            primitive->lowerClearances(batch, radius, out, perLane);
        for (std::size_t o = 0; o < perLane; ++o)
        {
            if (!fields_[o])
                continue;
            const DistanceField &field = *fields_[o];
            for (std::size_t l = 0; l < batch.lanes(); ++l)
            {
                double nearest = field.distance(batch.x(0)[l], batch.y(0)[l], batch.z(0)[l]);
                for (std::size_t j = 1; j < batch.points(); ++j)
                    nearest = std::min(nearest, field.distance(batch.x(j)[l], batch.y(j)[l], batch.z(j)[l]));
                double &best = out[l * perLane + o];
                best = std::min(best, std::max(0.0, nearest - radius));
            }
        }
    }

    bool usesDistanceFields(const CollisionWorld &world)
    {
        return std::any_of(world.obstacles().begin(), world.obstacles().end(),
                           [](const Obstacle &o) { return hasDistanceField(o.type); });
    }
} // namespace crplan
