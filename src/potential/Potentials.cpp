#include "crplan/potential/Potentials.hpp"
#include "crplan/core/detail/SampleBatch.hpp"

#include "crplan/collision/FieldClearances.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/core/JonesLimits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace crplan
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();

        /// Sum of the body samples' z, base origin excluded (for eq. 62's mean).
        double sampleHeightSum(const Backbone &backbone)
        {
            double sum = 0.0;
            for (std::size_t k = 1; k < backbone.points.size(); ++k)
                sum += backbone.points[k].z();
            return sum;
        }

        /// eq. 62's addition to OBS1: the mean z of the body samples.
        double obs2Term(ObstacleVariant variant, double heightSum, std::size_t samples)
        {
            return variant == ObstacleVariant::Obs2 ? heightSum / double(samples) : 0.0;
        }

        /// Below this (cm) apart, a clearance and the margin are left to the exact check: far
        /// above the rounding of either.
        constexpr double kRounding = 1e-9;

        enum class Contact
        {
            Clear,
            Touches,
            Unsure
        };

        /// What obstacle o's clearance says of contact (exact clearance ≤ margin): `value` is its
        /// field (or closed-form) clearance, the exact one at most max(0, value + contactSlack);
        /// `bound` a proven lower bound on the exact one. A closed form is exact: 0 is contact itself.
        Contact contactVerdict(double value, double bound, double contactSlack, double margin)
        {
            if (bound > margin + kRounding)
                return Contact::Clear;
            if (value + contactSlack < margin - kRounding || (contactSlack == 0.0 && value == 0.0))
                return Contact::Touches;
            return Contact::Unsure;
        }

        class ClearancePotential final : public ObstaclePotential
        {
        public:
            /// `fields` (optional) measures what has a distance field instead of `world`.
            ClearancePotential(const CollisionWorld &world, std::shared_ptr<const FieldClearances> fields,
                               ObstacleVariant variant)
                : world_(world)
                , fields_(std::move(fields))
                , variant_(variant)
            {
            }

            double evaluate(const SectionShape *shape, const Backbone &backbone) const override
            {
                thread_local std::vector<double> clearances;
                thread_local SampleBatch section;
                clearances.assign(minimaCount(), kInfinity);
                const Robot &robot = world_.robot();
                const unsigned m = world_.options().samplesPerSection;
                const std::size_t perSection = m + 2;
                if (measuresChains() && backbone.points.size() == 1 + robot.size() * perSection)
                    // The capsules of the given backbone, section by section, as lowerMinima takes them.
                    for (std::size_t i = 0; i < robot.size(); ++i)
                    {
                        section.assign(&backbone.points[i * perSection], perSection + 1, m,
                                       arcChordSagitta(shape[i], m));
                        lowerClearances(section, robot.section(i).radius, clearances.data());
                    }
                else
                    world_.obstacleClearances(shape, clearances.data()); // exact: no fields, no bounds
                return fromMinima(clearances.data(), sampleHeightSum(backbone), backbone.points.size() - 1, shape);
            }

            bool sectionwise(unsigned samplesPerSection) const override
            {
                return measuresChains() && world_.options().samplesPerSection == samplesPerSection;
            }
            /// Per obstacle its clearance; with fields also its proven lower bound (after all the clearances).
            std::size_t minimaCount() const override { return fields_ ? 2 * obstacles() : obstacles(); }
            void lowerMinima(const SampleBatch &batch, double radius, double *minima, bool *clear) const override
            {
                lowerClearances(batch, radius, minima);
                const std::size_t count = minimaCount();
                // Only a certain contact prunes: the rest is settled on the whole body (fromMinima).
                for (std::size_t l = 0; l < batch.lanes(); ++l)
                {
                    clear[l] = true;
                    for (std::size_t o = 0; o < obstacles() && clear[l]; ++o)
                        clear[l] = contactOf(minima + l * count, o) != Contact::Touches;
                }
            }
            double fromMinima(const double *minima, double heightSum, std::size_t samples,
                              const SectionShape *shape) const override
            {
                const double u = obstacleSum(minima, shape);
                return std::isfinite(u) ? u + obs2Term(variant_, heightSum, samples) : u;
            }
            bool usesHeights() const override { return variant_ == ObstacleVariant::Obs2; }

        private:
            bool measuresChains() const { return fields_ || world_.measuresChains(); }
            std::size_t obstacles() const { return world_.obstacleCount(); }
            void lowerClearances(const SampleBatch &batch, double radius, double *minima) const
            {
                if (fields_)
                    fields_->lowerClearancesAndBounds(batch, radius, minima);
                else
                    world_.lowerObstacleClearances(batch, radius, minima);
            }
            /// Obstacle o's verdict from one body's minima (closed forms and exact clearances are
            /// their own bounds, with no slack).
            Contact contactOf(const double *minima, std::size_t o) const
            {
                const double bound = minima[minimaCount() - obstacles() + o];
                return contactVerdict(minima[o], bound, fields_ ? fields_->contactSlack(o) : 0.0,
                                         world_.safetyMargin());
            }

            /// world_.inCollision(shape), the octomaps tested only on the capsules their fields
            /// neither certify clear nor find a leaf touching (docs/potentials.md §4.4 "Contact").
            bool inCollision(const SectionShape *shape) const
            {
                if (!fields_)
                    return world_.inCollision(shape);
                using Known = CollisionWorld::CapsuleKnown;
                return world_.inCollision(shape,
                                          [this](const Eigen::Vector3d &a, const Eigen::Vector3d &b, double r)
                                          {
                                              if (fields_->segmentBound(a, b) - r > kRounding)
                                                  return Known::Clear;
                                              return fields_->touchWitness(a, b, r) ? Known::Touches : Known::Unknown;
                                          });
            }

            /// eq. 56/57: Σ_o 1/d_o, +inf exactly where world_.inCollision(shape). The minima settle
            /// contact where their bounds allow; otherwise the exact check does, and where it finds
            /// room that a field did not (d_o ≤ margin), d_o is measured exactly.
            double obstacleSum(const double *minima, const SectionShape *shape) const
            {
                const double margin = world_.safetyMargin();
                bool unsure = false;
                for (std::size_t o = 0; o < obstacles(); ++o)
                {
                    const Contact c = contactOf(minima, o);
                    if (c == Contact::Touches)
                        return kInfinity;
                    unsure = unsure || c == Contact::Unsure;
                }
                if (unsure && inCollision(shape))
                    return kInfinity;
                thread_local std::vector<double> exact;
                exact.clear();
                double u = 0.0;
                for (std::size_t o = 0; o < obstacles(); ++o)
                {
                    double d = minima[o];
                    if (!(d > margin))
                    {
                        if (exact.empty())
                        {
                            exact.resize(world_.obstacleCount());
                            world_.obstacleClearances(shape, exact.data());
                        }
                        // Clear by the exact check: its clearance exceeds the margin (to rounding).
                        d = std::max(exact[o], std::nextafter(margin, kInfinity));
                    }
                    u += 1.0 / d;
                }
                return u;
            }

            const CollisionWorld &world_;
            std::shared_ptr<const FieldClearances> fields_;
            ObstacleVariant variant_;
        };

        struct Axis
        {
            Eigen::Vector3d point, direction;
            double contactDistance;

            double distance(const Eigen::Vector3d &p) const
            {
                const Eigen::Vector3d v = p - point;
                return (v - v.dot(direction) * direction).norm();
            }
        };

        class ThesisPotential final : public ObstaclePotential
        {
        public:
            ThesisPotential(std::vector<Axis> axes, ObstacleVariant variant)
                : axes_(std::move(axes))
                , variant_(variant)
            {
            }

            double evaluate(const SectionShape *, const Backbone &backbone) const override
            {
                thread_local std::vector<double> nearest;
                nearest.assign(axes_.size(), kInfinity);
                for (std::size_t a = 0; a < axes_.size(); ++a)
                    for (std::size_t k = 1; k < backbone.points.size(); ++k)
                        nearest[a] = std::min(nearest[a], axes_[a].distance(backbone.points[k]));
                return fromMinima(nearest.data(), sampleHeightSum(backbone), backbone.points.size() - 1, nullptr);
            }

            bool sectionwise(unsigned) const override { return true; }
            std::size_t minimaCount() const override { return axes_.size(); }
            void lowerMinima(const SampleBatch &batch, double, double *nearest, bool *clear) const override
            {
                // Points only (no capsules); point 0 is not a sample of these sections.
                for (std::size_t l = 0; l < batch.lanes(); ++l)
                {
                    double *lane = nearest + l * axes_.size();
                    clear[l] = true;
                    for (std::size_t a = 0; a < axes_.size(); ++a)
                    {
                        for (std::size_t k = 1; k < batch.points(); ++k)
                            lane[a] = std::min(lane[a], axes_[a].distance(batch.point(k, l)));
                        clear[l] = clear[l] && !inContact(a, lane[a]);
                    }
                }
            }
            double fromMinima(const double *nearest, double heightSum, std::size_t samples,
                              const SectionShape *) const override
            {
                double u = 0.0;
                for (std::size_t a = 0; a < axes_.size(); ++a)
                {
                    if (inContact(a, nearest[a]))
                        return kInfinity;
                    u += 1.0 / nearest[a];
                }
                return u + obs2Term(variant_, heightSum, samples);
            }
            bool usesHeights() const override { return variant_ == ObstacleVariant::Obs2; }

        private:
            /// docs/planners.md: contact when min_j d_j − 1e-6 ≤ cylinder radius + arm radius (+ safety margin).
            bool inContact(std::size_t a, double nearest) const { return nearest - 1e-6 <= axes_[a].contactDistance; }

            std::vector<Axis> axes_;
            ObstacleVariant variant_;
        };
    } // namespace

    bool ObstaclePotential::sectionwise(unsigned) const
    {
        return false;
    }

    std::size_t ObstaclePotential::minimaCount() const
    {
        return 0;
    }

    void ObstaclePotential::lowerMinima(const SampleBatch &, double, double *, bool *) const
    {
        throw std::logic_error("this obstacle potential has no section-by-section form");
    }

    double ObstaclePotential::fromMinima(const double *, double, std::size_t, const SectionShape *) const
    {
        throw std::logic_error("this obstacle potential has no section-by-section form");
    }

    bool ObstaclePotential::usesHeights() const
    {
        return false;
    }

    AttractiveVariant parseAttractiveVariant(const std::string &name)
    {
        if (name == "eq49")
            return AttractiveVariant::Eq49;
        if (name == "eq50")
            return AttractiveVariant::Eq50;
        throw InputError("attractive potential '" + name + "': expected eq49 or eq50");
    }

    ObstacleVariant parseObstacleVariant(const std::string &name)
    {
        if (name == "obs1")
            return ObstacleVariant::Obs1;
        if (name == "obs2")
            return ObstacleVariant::Obs2;
        throw InputError("obstacle potential '" + name + "': expected obs1 or obs2");
    }

    double attractiveTerm(const Eigen::Vector3d &point, const Eigen::Vector3d &goal, AttractiveVariant variant)
    {
        return variant == AttractiveVariant::Eq50 ? (point - goal).norm() : (point - goal).squaredNorm();
    }

    double attractiveFromSum(double sum, AttractiveVariant variant)
    {
        return variant == AttractiveVariant::Eq50 ? sum : std::sqrt(sum);
    }

    double attractivePotential(const Eigen::Vector3d *points, const Eigen::Vector3d *goal, std::size_t n,
                               AttractiveVariant variant)
    {
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            sum += attractiveTerm(points[i], goal[i], variant);
        return attractiveFromSum(sum, variant);
    }

    namespace
    {
        /// x^k, k > 0, by repeated squaring: for k = 2 exactly x·x, with no library call.
        double integerPower(double x, int k)
        {
            double result = 1.0;
            for (; k > 0; k >>= 1, x *= x)
                if (k & 1)
                    result *= x;
            return result;
        }

        /// eq. 55's term of a section within its limits.
        double limitTermWithin(const SectionParams &params, const SectionShape &shape, int k)
        {
            return integerPower(2.0 * (shape.s - params.midLength()) / (params.lMax - params.lMin), k);
        }
    } // namespace

    double sectionLimitTerm(const SectionParams &params, const SectionShape &shape, int k)
    {
        return JonesLimits(params).contains(shape) ? limitTermWithin(params, shape, k) : kInfinity;
    }

    double sectionLimitTerm(const SectionParams &params, const SectionShape &shape, const SectionBend &bend, int k)
    {
        return JonesLimits(params).contains(shape, bend) ? limitTermWithin(params, shape, k) : kInfinity;
    }

    double limitPotential(const Robot &robot, const SectionShape *shape, int k, const SectionBend *bends)
    {
        double u = 0.0;
        for (std::size_t i = 0; i < robot.size() && std::isfinite(u); ++i)
            u += bends ? sectionLimitTerm(robot.section(i), shape[i], bends[i], k)
                       : sectionLimitTerm(robot.section(i), shape[i], k);
        return u;
    }

    std::unique_ptr<ObstaclePotential> makeClearancePotential(const CollisionWorld &world, ObstacleVariant variant)
    {
        // Octomaps and meshes cost ms per body when measured exactly (docs/potentials.md §4.4).
        return std::make_unique<ClearancePotential>(world, world.distanceFields(), variant);
    }

    std::unique_ptr<ObstaclePotential> makeThesisPotential(const CollisionWorld &world, ObstacleVariant variant)
    {
        double armRadius = 0.0;
        for (const auto &s : world.robot().sections())
            armRadius = std::max(armRadius, s.radius);
        std::vector<Axis> axes;
        for (const Obstacle &o : world.obstacles())
        {
            if (o.type != Obstacle::Type::Cylinder)
                throw InputError("thesis_compat supports cylinder obstacles only ('" + o.name + "' is not one)");
            axes.push_back({o.center, o.axis.normalized(), o.radius + armRadius + world.safetyMargin()});
        }
        return std::make_unique<ThesisPotential>(std::move(axes), variant);
    }

    void normalisePotentials(std::vector<double> &values)
    {
        PotentialRange range;
        for (const double v : values)
            range.include(v);
        for (double &v : values)
            if (std::isfinite(v))
                v = range.normalised(v);
    }
} // namespace crplan
