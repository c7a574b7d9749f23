#include "crplan/collision/FieldClearances.hpp"

#include "crplan/collision/detail/FieldLookup.hpp"
#include "crplan/collision/detail/PrimitiveObstacle.hpp"
#include "crplan/core/detail/HotLoop.hpp"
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
        double nearest[SampleBatch::kMaxLanes];
        for (std::size_t o = 0; o < perLane; ++o)
        {
            if (!fields_[o] || fields_[o]->cellCount() == 0)
                continue; // a primitive, or nothing occupied: +inf stays
            nearestLanes(*fields_[o], batch, nearest);
            for (std::size_t l = 0; l < batch.lanes(); ++l)
            {
                double &best = out[l * perLane + o];
                best = std::min(best, std::max(0.0, nearest[l] - radius));
            }
        }
    }

    CRPLAN_HOT_LOOP void FieldClearances::nearestLanes(const DistanceField &field, const SampleBatch &batch,
                                                       double *nearest)
    {
        // Four lanes at a time over the padded lanes (those past lanes() repeat a real one).
        for (std::size_t l = 0; l < batch.paddedLanes(); l += kLanes4)
        {
            Lanes4 least = field.distanceAt(loadLanes(batch.x(0) + l), loadLanes(batch.y(0) + l),
                                            loadLanes(batch.z(0) + l));
            for (std::size_t j = 1; j < batch.points(); ++j)
                least = lanesMin(least, field.distanceAt(loadLanes(batch.x(j) + l), loadLanes(batch.y(j) + l),
                                                         loadLanes(batch.z(j) + l)));
            storeLanes(nearest + l, least);
        }
    }

    bool usesDistanceFields(const CollisionWorld &world)
    {
        return std::any_of(world.obstacles().begin(), world.obstacles().end(),
                           [](const Obstacle &o) { return hasDistanceField(o.type); });
    }
} // namespace crplan
