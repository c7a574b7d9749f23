#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/core/detail/SampleBatch.hpp"

#include "crplan/collision/FieldClearances.hpp"
#include "crplan/collision/detail/AnalyticDistance.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/collision/detail/FclObstacles.hpp"
#include "crplan/scene/ObstacleGeometry.hpp"
#include "crplan/collision/detail/PrimitiveObstacle.hpp"
#include "crplan/collision/detail/VoxelObstacle.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <mutex>
#include <optional>

namespace crplan
{
    namespace
    {
        constexpr double infinity = std::numeric_limits<double>::infinity();
        /// How far below the clearance's excess over the margin marginExcess may report it: far
        /// from obstacles a search that may stop within 1/(1 + this) of the answer is much cheaper,
        /// and a certificate loses little (docs/motion-model.md §4).
        constexpr double kCertificationTolerance = 0.25;
        /// The same for the distance fields' bound (BodyOptions::fieldBounds): it may fall short of
        /// their upper bound by 3/4 of the excess and still answer for them. Reading it costs about as
        /// much as a touch test, a search near a map ten times more; a looser bound only adds a few
        /// halvings to a certificate (docs/motion-model.md §4, benchmarks/README.md).
        constexpr double kFieldTolerance = 3.0;

        /// Calls visit(k, l) for every pair of capsules of sections at least two apart, until it
        /// returns true.
        template <typename Visit> bool forNonAdjacentPairs(const detail::CapsuleChain &body, unsigned perSection, Visit visit)
        {
            for (std::size_t k = 0; k < body.size(); ++k)
                for (std::size_t l = (body.section(k) + 2) * std::size_t(perSection); l < body.size(); ++l)
                    if (visit(k, l))
                        return true;
            return false;
        }

        /// The signed gap between capsules k and l: negative where they overlap.
        double pairGap(const detail::CapsuleChain &body, std::size_t k, std::size_t l)
        {
            const double d = detail::segmentSegmentDistance(body.start(k), body.end(k), body.start(l), body.end(l));
            return d - body.radius(k) - body.radius(l);
        }

        double pairClearance(const detail::CapsuleChain &body, std::size_t k, std::size_t l)
        {
            return std::max(0.0, pairGap(body, k, l));
        }

        /// `robot` with every section's radius grown by `margin`.
        Robot grownBy(const Robot &robot, double margin)
        {
            std::vector<SectionParams> sections = robot.sections();
            for (SectionParams &section : sections)
                section.radius += margin;
            return Robot(robot.name(), sections, robot.basePose());
        }
    } // namespace

    struct CollisionWorld::Impl
    {
        Impl(const Scene &scene, BodyOptions opts)
            : options(opts)
            , obstacles(scene.obstacles)
            , safetyMargin(checkedMargin(scene))
            , exact{scene.robot, {}}
            , grown{grownBy(scene.robot, safetyMargin), {}}
        {
            // The first working state, built now so that a bad option is reported here.
            exact.pool.push_back(std::make_unique<detail::BodyQuery>(exact.robot, options.samplesPerSection));
            std::vector<std::unique_ptr<detail::ObstacleModel>> voxels;
            std::vector<std::size_t> viaFcl;
            for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
            {
                const Obstacle &o = scene.obstacles[i];
                validateObstacle(o);
                if (options.analyticDistances && detail::PrimitiveObstacle::handles(o.type))
                    models.push_back(std::make_unique<detail::PrimitiveObstacle>(o, i));
                else if (options.analyticDistances && o.type == Obstacle::Type::Octomap)
                    voxels.push_back(std::make_unique<detail::VoxelObstacle>(o, i));
                else
                    viaFcl.push_back(i);
            }
            // Cheapest first, so that inCollision() stops early.
            fieldCovered.assign(models.size(), false);
            fieldCovered.resize(models.size() + voxels.size(), true);
            std::move(voxels.begin(), voxels.end(), std::back_inserter(models));
            if (!viaFcl.empty())
            {
                fieldCovered.push_back(std::all_of(viaFcl.begin(), viaFcl.end(), [&](std::size_t i)
                                                   { return hasDistanceField(scene.obstacles[i].type); }));
                const Eigen::AlignedBox3d bounds = scene.bounds();
                const Eigen::Vector3d margin = Eigen::Vector3d::Constant(exact.robot.reach());
                models.push_back(std::make_unique<detail::FclObstacles>(
                    scene, viaFcl, Eigen::AlignedBox3d(bounds.min() - margin, bounds.max() + margin)));
            }
        }

        static double checkedMargin(const Scene &scene)
        {
            if (!std::isfinite(scene.safetyMargin) || scene.safetyMargin < 0.0)
                throw InputError(scene.path + ": safety_margin must be a finite number >= 0 (got " +
                                 std::to_string(scene.safetyMargin) + ")");
            return scene.safetyMargin;
        }

        /// The capsules a query builds, from `robot`'s radii, and the working states built for them.
        struct BodyModel
        {
            Robot robot;
            mutable std::vector<std::unique_ptr<detail::BodyQuery>> pool; ///< one per thread that ever queried
        };

        /// A BodyQuery of `model` borrowed from its pool for one call, holding the body of `shape`.
        class Lease
        {
        public:
            Lease(const Impl &impl, const BodyModel &model, const SectionShape *shape)
                : impl_(impl)
                , model_(model)
            {
                for (std::size_t i = 0; i < model.robot.size(); ++i)
                    if (!std::isfinite(shape[i].s) || !std::isfinite(shape[i].kappa) || !std::isfinite(shape[i].phi))
                        throw InputError("collision query: section " + std::to_string(i + 1) +
                                         " has a non-finite shape value");
                {
                    const std::lock_guard<std::mutex> lock(impl.poolMutex);
                    if (!model.pool.empty())
                    {
                        query_ = std::move(model.pool.back());
                        model.pool.pop_back();
                    }
                }
                if (!query_)
                    query_ = std::make_unique<detail::BodyQuery>(model.robot, impl.options.samplesPerSection);
                query_->update(model.robot, shape);
            }
            Lease(const Lease &) = delete;
            Lease &operator=(const Lease &) = delete;
            ~Lease()
            {
                const std::lock_guard<std::mutex> lock(impl_.poolMutex);
                model_.pool.push_back(std::move(query_));
            }
            detail::BodyQuery &operator*() const { return *query_; }

        private:
            const Impl &impl_;
            const BodyModel &model_;
            std::unique_ptr<detail::BodyQuery> query_;
        };

        unsigned perSection() const { return options.samplesPerSection + 2; }

        /// Two non-adjacent capsules of `body`, whose radii are grown by `growth`, within `growth` of
        /// each other (their true radii's gap at most `growth`).
        bool selfTouches(const detail::CapsuleChain &body, double growth) const
        {
            return forNonAdjacentPairs(body, perSection(),
                                       [&](std::size_t k, std::size_t l) {
                                           return body.box(k).intersects(body.box(l)) &&
                                                  pairGap(body, k, l) <= -growth;
                                       });
        }

        double selfClearance(const detail::CapsuleChain &body, double bound) const
        {
            double best = bound;
            forNonAdjacentPairs(body, perSection(),
                                [&](std::size_t k, std::size_t l)
                                {
                                    // Grown boxes: their gap bounds the surfaces' distance below.
                                    if (boxGap(body.box(k), body.box(l)) < best)
                                        best = std::min(best, pairClearance(body, k, l));
                                    return best <= 0.0;
                                });
            return best;
        }

        /// The least of the models' (and, when enabled, the self) clearances, exact below `bound`
        /// (or a lower bound within `tolerance`: ObstacleModel::lowerClearance). `fields`, when
        /// given, answer for the models they cover where their proven lower bound is within
        /// kFieldTolerance of their upper one (or of what the other models leave).
        double obstacleClearance(detail::BodyQuery &query, double bound,
                                 const detail::ClearanceTolerance &tolerance = {},
                                 const FieldClearances *fields = nullptr) const
        {
            double best = bound;
            std::optional<bool> settled; // by the fields, asked once: after the cheaper models
            for (std::size_t i = 0; i < models.size(); ++i)
            {
                if (fields && fieldCovered[i])
                {
                    if (!settled)
                    {
                        const FieldClearances::Bounds b = fields->bodyBounds(query.body);
                        settled = b.lower >= detail::ClearanceTolerance{tolerance.floor, kFieldTolerance}.cut(std::min(b.upper, best));
                        if (*settled)
                            best = std::min(best, b.lower);
                    }
                    if (*settled)
                        continue;
                }
                best = std::min(best, models[i]->lowerClearance(query, best, tolerance));
            }
            return best;
        }

        /// The obstacles' and, when enabled, the self clearance, exact below `bound`.
        double clearance(detail::BodyQuery &query, double bound) const
        {
            const double best = obstacleClearance(query, bound);
            return options.selfCollision ? selfClearance(query.body, best) : best;
        }

        /// Contact of the grown body: every model's touch test on capsules grown by the margin is
        /// the test "clearance ≤ margin", at the cost of the margin-free one. `listed`: the capsules
        /// not in grownQuery.listed are known clear of the octomaps and meshes.
        bool touches(detail::BodyQuery &grownQuery, bool listed = false) const
        {
            for (const auto &model : models)
                if (listed ? model->touchesAmong(grownQuery, grownQuery.listed) : model->touches(grownQuery))
                    return true;
            return options.selfCollision && selfTouches(grownQuery.body, safetyMargin);
        }

        BodyOptions options;
        std::vector<Obstacle> obstacles;
        double safetyMargin;
        BodyModel exact; ///< the robot's own capsules: clearances
        BodyModel grown; ///< the capsules grown by the safety margin: contact
        std::vector<std::unique_ptr<detail::ObstacleModel>> models;
        std::vector<bool> fieldCovered; ///< per model: all of its obstacles have distance fields
        mutable std::mutex poolMutex;
        mutable std::once_flag fieldsBuilt;
        mutable std::shared_ptr<const FieldClearances> fields;
    };

    CollisionWorld::CollisionWorld(const Scene &scene, BodyOptions options)
        : impl_(std::make_unique<Impl>(scene, options))
    {
        if (options.fieldBounds)
            distanceFields(); // now: marginExcess reads impl_->fields, which never changes after
    }

    CollisionWorld::~CollisionWorld() = default;

    const Robot &CollisionWorld::robot() const
    {
        return impl_->exact.robot;
    }
    const BodyOptions &CollisionWorld::options() const
    {
        return impl_->options;
    }
    const std::vector<Obstacle> &CollisionWorld::obstacles() const
    {
        return impl_->obstacles;
    }
    std::size_t CollisionWorld::obstacleCount() const
    {
        return impl_->obstacles.size();
    }

    double CollisionWorld::safetyMargin() const
    {
        return impl_->safetyMargin;
    }

    bool CollisionWorld::inCollision(const SectionShape *shape) const
    {
        const Impl::Lease lease(*impl_, impl_->grown, shape);
        return impl_->touches(*lease);
    }

    bool CollisionWorld::inCollision(const SectionShape *shape, const CapsuleFilter &known) const
    {
        const Impl::Lease lease(*impl_, impl_->grown, shape);
        detail::BodyQuery &query = *lease;
        query.listed.clear();
        for (std::size_t k = 0; k < query.body.size(); ++k)
            switch (known(query.body.start(k), query.body.end(k), query.body.radius(k)))
            {
            case CapsuleKnown::Touches:
                return true;
            case CapsuleKnown::Unknown:
                query.listed.push_back(std::uint32_t(k));
                break;
            case CapsuleKnown::Clear:
                break;
            }
        return impl_->touches(query, true);
    }

    double CollisionWorld::clearance(const SectionShape *shape) const
    {
        return clearance(shape, infinity);
    }

    double CollisionWorld::clearance(const SectionShape *shape, double bound) const
    {
        const Impl::Lease lease(*impl_, impl_->exact, shape);
        return impl_->clearance(*lease, bound);
    }

    double CollisionWorld::marginExcess(const SectionShape *shape, double enough) const
    {
        if (!withinLimits(robot(), shape))
            return -infinity;
        const double margin = impl_->safetyMargin;
        const Impl::Lease lease(*impl_, impl_->exact, shape);
        // fields never changes once the constructor has built them (options().fieldBounds).
        const FieldClearances *fields = impl_->options.fieldBounds ? impl_->fields.get() : nullptr;
        const double obstacles =
            impl_->obstacleClearance(*lease, margin + enough, {margin, kCertificationTolerance}, fields) - margin;
        if (!impl_->options.selfCollision || !(obstacles > 0.0))
            return obstacles;
        // Both capsules of a pair move, so their gap may close twice as fast as MotionBound's
        // clearance rate (docs/motion-model.md §3): half the pair's excess keeps that rate.
        const double wanted = std::min(enough, obstacles);
        return std::min(obstacles, 0.5 * (impl_->selfClearance((*lease).body, margin + 2.0 * wanted) - margin));
    }

    void CollisionWorld::obstacleClearances(const SectionShape *shape, double *out) const
    {
        const Impl::Lease lease(*impl_, impl_->exact, shape);
        for (const auto &model : impl_->models)
            model->clearances(*lease, out);
    }

    bool CollisionWorld::measuresChains() const
    {
        return std::all_of(impl_->models.begin(), impl_->models.end(),
                           [](const auto &model) { return model->measuresChains(); });
    }

    void CollisionWorld::lowerObstacleClearances(const SampleBatch &batch, double radius, double *out) const
    {
        for (const auto &model : impl_->models)
            model->lowerClearances(batch, radius, out, obstacleCount());
    }

    double CollisionWorld::selfClearance(const SectionShape *shape) const
    {
        const Impl::Lease lease(*impl_, impl_->exact, shape);
        return impl_->selfClearance((*lease).body, infinity);
    }

    std::shared_ptr<const FieldClearances> CollisionWorld::distanceFields() const
    {
        std::call_once(impl_->fieldsBuilt,
                       [this]
                       {
                           if (usesDistanceFields(*this))
                               impl_->fields = std::make_shared<const FieldClearances>(*this);
                       });
        return impl_->fields;
    }

    ShapeExcess marginExcessOf(const CollisionWorld &world)
    {
        return [&world](const SectionShape *shape, double enough) { return world.marginExcess(shape, enough); };
    }

    MotionCertifier sceneCertifier(const Scene &scene, const CollisionWorld &world, ShapeInterpolation interpolation)
    {
        return MotionCertifier(scene.robot, scene.motionMode, interpolation, world.options().samplesPerSection,
                               marginExcessOf(world));
    }
} // namespace crplan
