#include "crplan/collision/FieldClearances.hpp"

#include "crplan/collision/detail/CapsuleChain.hpp"
#include "crplan/collision/detail/FieldLookup.hpp"
#include "crplan/collision/detail/PrimitiveObstacle.hpp"
#include "crplan/core/detail/HotLoop.hpp"
#include "crplan/core/detail/SampleBatch.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <limits>

namespace crplan
{
    namespace
    {
        /// A lower bound on the distance from the segment [a, b] of length `length` to an obstacle
        /// that is at least `da` from a and `db` from b (docs/potentials.md §4.4 "Contact"). An
        /// obstacle point x whose nearest point of the segment lies at t from a, inside it, is
        /// δ from it with δ² = |x − a|² − t² = |x − b|² − (length − t)², so δ² ≥ the least over t
        /// of max(da² − t², db² − (length − t)²), met where the two are equal (clamped to the
        /// segment). One nearest to the end a is |x − a| ≥ max(da, db − length) from it (the
        /// triangle inequality), and likewise at b.
        // For `double` and Lanes4; always inlined, as DistanceField::distanceAt (detail/FieldLookup.hpp):
        // Lanes4 is passed differently in measureLanes' AVX2 clone than in baseline code.
        template <class T>
        __attribute__((always_inline)) inline T segmentDistanceBound(const T &da, const T &db, const T &chord)
        {
            const T zero{};
            const T length = lanesMax(chord, zero + 1e-12); // a longer segment only lowers the bound
            const T t = lanesMin(lanesMax((da * da - db * db + length * length) / (2.0 * length), zero), length);
            const T u = length - t;
            const T across = detail::field_lookup::root(lanesMax(lanesMax(da * da - t * t, db * db - u * u), zero));
            return lanesMin(across, lanesMin(lanesMax(da, db - length), lanesMax(db, da - length)));
        }

        /// A lower bound on the exact distance to the field's obstacle at a point of the reach box
        /// where the field reads `value` (DistanceField::errors()).
        template <class T> T distanceBound(const T &value, const FieldErrors &errors)
        {
            const T zero{};
            return lanesMax(lanesMin(value - errors.over, zero + errors.band), zero);
        }
    } // namespace

    FieldClearances::FieldClearances(const CollisionWorld &world, const DistanceFieldOptions &options)
        : fields_(world.obstacleCount())
        , builds_(world.obstacleCount())
        , maps_(world.obstacleCount())
    {
        for (std::size_t o = 0; o < world.obstacleCount(); ++o)
        {
            const Obstacle &obstacle = world.obstacles()[o];
            if (!hasDistanceField(obstacle.type))
            {
                primitives_.push_back(std::make_unique<detail::PrimitiveObstacle>(obstacle, o));
                continue;
            }
            builds_[o] = buildDistanceField(obstacle, world.robot(), options);
            fields_[o] = std::make_unique<const DistanceField>(std::move(builds_[o].field));
            builds_[o].field = {}; // held once, in fields_
            if (obstacle.type == Obstacle::Type::Octomap)
                maps_[o] = {obstacle.octree, obstacle.pose.inverse(), obstacle.scale};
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
        lowerClearances(batch, radius, out, obstacleCount(), false);
    }

    void FieldClearances::lowerClearancesAndBounds(const SampleBatch &batch, double radius, double *out) const
    {
        lowerClearances(batch, radius, out, 2 * obstacleCount(), true);
    }

    void FieldClearances::lowerClearances(const SampleBatch &batch, double radius, double *out, std::size_t stride,
                                          bool withBounds) const
    {
        const std::size_t n = obstacleCount();
        for (const auto &primitive : primitives_)
            primitive->lowerClearances(batch, radius, out, stride);
        // A capsule's field clearance is the least field distance at its ends less its radius:
        // the arc chords' (points 0 … m, grown by the sagitta), the dead length's (m … end). Not
        // clamped at 0: how deep the field sees the body proves contact (contactSlack).
        double arc[SampleBatch::kMaxLanes], dead[SampleBatch::kMaxLanes], bound[SampleBatch::kMaxLanes];
        for (std::size_t o = 0; o < n; ++o)
        {
            const bool field = fields_[o] && fields_[o]->cellCount() > 0;
            if (field)
                measureLanes(*fields_[o], batch, arc, dead, bound);
            for (std::size_t l = 0; l < batch.lanes(); ++l)
            {
                double *lane = out + l * stride;
                if (field)
                    lane[o] = std::min({lane[o], arc[l] - (radius + batch.sagitta(l)), dead[l] - radius});
                if (withBounds)
                    // A closed form is exact: its running minimum is its bound's.
                    lane[n + o] = field ? std::min(lane[n + o], bound[l] - radius) : lane[o];
            }
        }
    }

    CRPLAN_HOT_LOOP void FieldClearances::measureLanes(const DistanceField &field, const SampleBatch &batch,
                                                       double *arc, double *dead, double *bound)
    {
        const std::size_t m = batch.arcSegments();
        const FieldErrors &errors = field.errors();
        double sagitta[SampleBatch::kMaxLanes];
        for (std::size_t l = 0; l < batch.paddedLanes(); ++l)
            sagitta[l] = batch.sagitta(l);
        // Four lanes at a time over the padded lanes (those past lanes() repeat a real one).
        for (std::size_t l = 0; l < batch.paddedLanes(); l += kLanes4)
        {
            const Lanes4 zero{};
            const Lanes4 growth = loadLanes(sagitta + l);
            Lanes4 arcLeast = zero + std::numeric_limits<double>::infinity(), deadLeast = arcLeast,
                   boundLeast = arcLeast, previousLow{};
            Lanes4 px{}, py{}, pz{};
            for (std::size_t j = 0; j < batch.points(); ++j)
            {
                const Lanes4 x = loadLanes(batch.x(j) + l), y = loadLanes(batch.y(j) + l), z = loadLanes(batch.z(j) + l);
                const Lanes4 value = field.distanceAt(x, y, z);
                if (j <= m)
                    arcLeast = lanesMin(arcLeast, value);
                if (j >= m)
                    deadLeast = lanesMin(deadLeast, value);
                const Lanes4 low = distanceBound(value, errors);
                if (j > 0)
                {
                    const Lanes4 dx = x - px, dy = y - py, dz = z - pz;
                    const Lanes4 length = detail::field_lookup::root(dx * dx + dy * dy + dz * dz);
                    const Lanes4 segment = segmentDistanceBound(previousLow, low, length);
                    boundLeast = lanesMin(boundLeast, j <= m ? segment - growth : segment);
                }
                previousLow = low;
                px = x;
                py = y;
                pz = z;
            }
            storeLanes(arc + l, arcLeast);
            storeLanes(dead + l, deadLeast);
            storeLanes(bound + l, boundLeast);
        }
    }

    double FieldClearances::segmentBound(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const
    {
        double least = std::numeric_limits<double>::infinity();
        for (const auto &field : fields_)
            if (field && field->cellCount() > 0)
                least = std::min(least, segmentDistanceBound(distanceBound(field->distance(a), field->errors()),
                                                             distanceBound(field->distance(b), field->errors()),
                                                             (b - a).norm()));
        return least;
    }

    FieldClearances::Bounds FieldClearances::bodyBounds(const detail::CapsuleChain &body) const
    {
        const auto &points = body.backbone().points;
        Bounds bounds;
        for (const auto &field : fields_)
        {
            if (!field || field->cellCount() == 0)
                continue;
            const FieldErrors &errors = field->errors();
            const Eigen::AlignedBox3d grid = field->bounds();
            // A point's distance to the obstacle is at least its value less `over` from the parts
            // the grid holds, and from those it leaves out (outside the grid's box) at least `band`
            // and at least the point's depth inside the box (docs/potentials.md §4.4 "Error bound").
            const auto lowerAt = [&](const Eigen::Vector3d &p, double value)
            {
                const double depth = std::min((p - grid.min()).minCoeff(), (grid.max() - p).minCoeff());
                return std::max(0.0, std::min(value - errors.over, std::max(errors.band, depth)));
            };
            // Each point read once: consecutive capsules share their joint. A capsule is at most
            // its ends' distances (value + under) less its radius from the obstacle.
            double atStart = field->distance(points[0]), lowerStart = lowerAt(points[0], atStart);
            for (std::size_t k = 0; k < body.size(); ++k)
            {
                const double atEnd = field->distance(points[k + 1]), lowerEnd = lowerAt(points[k + 1], atEnd);
                const double r = body.radius(k);
                bounds.lower = std::min(bounds.lower,
                                        segmentDistanceBound(lowerStart, lowerEnd, (points[k + 1] - points[k]).norm()) - r);
                bounds.upper = std::min(bounds.upper, std::max(0.0, std::min(atStart, atEnd) + errors.under - r));
                atStart = atEnd;
                lowerStart = lowerEnd;
            }
        }
        bounds.lower = std::max(bounds.lower, 0.0); // a clearance is never negative
        return bounds;
    }

    bool FieldClearances::touchWitness(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double r) const
    {
        for (std::size_t o = 0; o < obstacleCount(); ++o)
        {
            const DistanceField *field = fields_[o].get();
            const Map &map = maps_[o];
            if (!map.tree || !field || field->cellCount() == 0)
                continue;
            const double step = 0.5 * field->resolution();
            for (const Eigen::Vector3d &p : {a, Eigen::Vector3d(0.5 * (a + b)), b})
            {
                // The field falls towards the nearest obstacle; a point a little less than r from p
                // that way is within r of the segment, and an occupied leaf holding it touches the
                // capsule as the exact test has it (distance to the leaf ≤ r).
                Eigen::Vector3d slope;
                for (int i = 0; i < 3; ++i)
                {
                    const Eigen::Vector3d e = step * Eigen::Vector3d::Unit(i);
                    slope[i] = field->distance(p + e) - field->distance(p - e);
                }
                if (!(slope.norm() > 0.0))
                    continue;
                const Eigen::Vector3d q = map.toMap * (p - 0.999 * r * slope.normalized()) / map.scale;
                const octomap::OcTreeNode *leaf = map.tree->search(q.x(), q.y(), q.z());
                if (leaf && map.tree->isNodeOccupied(leaf))
                    return true;
            }
        }
        return false;
    }

    bool usesDistanceFields(const CollisionWorld &world)
    {
        return std::any_of(world.obstacles().begin(), world.obstacles().end(),
                           [](const Obstacle &o) { return hasDistanceField(o.type); });
    }
} // namespace crplan
