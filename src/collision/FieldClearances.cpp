#include "crplan/collision/FieldClearances.hpp"

#include "crplan/collision/detail/FieldLookup.hpp"
#include "crplan/collision/detail/PrimitiveObstacle.hpp"
#include "crplan/core/detail/HotLoop.hpp"
#include "crplan/core/detail/SampleBatch.hpp"

#include <algorithm>
#include <limits>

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
        // A capsule's field clearance is the least field distance at its ends less its radius:
        // the arc chords' (points 0 … m, grown by the sagitta), the dead length's (m … end).
        const std::size_t m = batch.arcSegments();
        double arc[SampleBatch::kMaxLanes], dead[SampleBatch::kMaxLanes];
        for (std::size_t o = 0; o < perLane; ++o)
        {
            if (!fields_[o] || fields_[o]->cellCount() == 0)
                continue; // a primitive, or nothing occupied: +inf stays
            nearestLanes(*fields_[o], batch, 0, m + 1, arc);
            nearestLanes(*fields_[o], batch, m, batch.points(), dead);
            for (std::size_t l = 0; l < batch.lanes(); ++l)
            {
                double &best = out[l * perLane + o];
                best = std::min(best, std::max(0.0, std::min(arc[l] - (radius + batch.sagitta(l)), dead[l] - radius)));
            }
        }
    }

    CRPLAN_HOT_LOOP void FieldClearances::nearestLanes(const DistanceField &field, const SampleBatch &batch,
                                                       std::size_t first, std::size_t end, double *nearest)
    {
        // Four lanes at a time over the padded lanes (those past lanes() repeat a real one).
        for (std::size_t l = 0; l < batch.paddedLanes(); l += kLanes4)
        {
            Lanes4 least = Lanes4{} + std::numeric_limits<double>::infinity();
            for (std::size_t j = first; j < end; ++j)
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
