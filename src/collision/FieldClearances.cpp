#include "crplan/collision/FieldClearances.hpp"

#include "crplan/collision/detail/FieldLookup.hpp"
#include "crplan/collision/detail/PrimitiveObstacle.hpp"
#include "crplan/core/detail/HotLoop.hpp"
#include "crplan/core/detail/SampleBatch.hpp"

#include <algorithm>
#include <limits>

namespace crplan
{
    namespace
    {
        /// A field obstacle's ClearanceBounds (docs/potentials.md §4.4 "Contact"). A capsule k of
        /// radius r_k and length L_k with ends a, b: the exact distance D is 1-Lipschitz, so the
        /// segment is at least min(D(a), D(b)) − L_k/2 from the obstacle, and D ≥ min(field −
        /// over, band) at a and b. Chords are no longer than their arc, s/m ≤ l_max/m, the dead
        /// length's halves d/2; a sagitta is at most half its chord.
        ClearanceBounds fieldBounds(const DistanceField &field, const CollisionWorld &world)
        {
            const unsigned m = world.options().samplesPerSection;
            double longest = 0.0, widest = 0.0;
            for (const SectionParams &section : world.robot().sections())
            {
                longest = std::max({longest, section.lMax / m, 0.5 * section.deadLength});
                widest = std::max(widest, section.radius + 0.5 * section.lMax / m);
            }
            const FieldErrors &errors = field.errors();
            return {errors.over + 0.5 * longest, errors.under, errors.band - 0.5 * longest - widest};
        }
    } // namespace

    FieldClearances::FieldClearances(const CollisionWorld &world, const DistanceFieldOptions &options)
        : fields_(world.obstacleCount())
        , builds_(world.obstacleCount())
        , bounds_(world.obstacleCount())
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
            if (fields_[o]->cellCount() > 0)
                bounds_[o] = fieldBounds(*fields_[o], world);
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
        // the arc chords' (points 0 … m, grown by the sagitta), the dead length's (m … end). Not
        // clamped at 0: how deep the field sees the body proves contact (ClearanceBounds).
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
                best = std::min({best, arc[l] - (radius + batch.sagitta(l)), dead[l] - radius});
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
