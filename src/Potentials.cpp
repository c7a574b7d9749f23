#include "crplan/Potentials.hpp"

#include "crplan/Error.hpp"
#include "crplan/JonesLimits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crplan
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();

        /// Mean z of the body samples, base origin excluded (eq. 62).
        double meanSampleHeight(const Backbone &backbone)
        {
            double sum = 0.0;
            for (std::size_t k = 1; k < backbone.points.size(); ++k)
                sum += backbone.points[k].z();
            return sum / double(backbone.points.size() - 1);
        }

        double obs2Term(ObstacleVariant variant, const Backbone &backbone)
        {
            return variant == ObstacleVariant::Obs2 ? meanSampleHeight(backbone) : 0.0;
        }

        class ClearancePotential final : public ObstaclePotential
        {
        public:
            ClearancePotential(const CollisionWorld &world, ObstacleVariant variant)
                : world_(world)
                , variant_(variant)
            {
            }

            double evaluate(const SectionShape *shape, const Backbone &backbone) const override
            {
                thread_local std::vector<double> clearances;
                clearances.resize(world_.obstacleCount());
                world_.obstacleClearances(shape, clearances.data());
                double u = 0.0;
                for (double c : clearances)
                {
                    if (c <= 0.0)
                        return kInfinity;
                    u += 1.0 / c;
                }
                return u + obs2Term(variant_, backbone);
            }

        private:
            const CollisionWorld &world_;
            ObstacleVariant variant_;
        };

        struct Axis
        {
            Eigen::Vector3d point, direction;
            double contactDistance;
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
                double u = 0.0;
                for (const Axis &axis : axes_)
                {
                    double nearest = kInfinity;
                    for (std::size_t k = 1; k < backbone.points.size(); ++k)
                    {
                        const Eigen::Vector3d v = backbone.points[k] - axis.point;
                        nearest = std::min(nearest, (v - v.dot(axis.direction) * axis.direction).norm());
                    }
                    if (nearest - 1e-6 <= axis.contactDistance)
                        return kInfinity;
                    u += 1.0 / nearest;
                }
                return u + obs2Term(variant_, backbone);
            }

        private:
            std::vector<Axis> axes_;
            ObstacleVariant variant_;
        };
    } // namespace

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

    double attractivePotential(const Eigen::Vector3d *points, const Eigen::Vector3d *goal, std::size_t n,
                               AttractiveVariant variant)
    {
        if (variant == AttractiveVariant::Eq50)
            return endpointDistanceSum(points, goal, n);
        double squared = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            squared += (points[i] - goal[i]).squaredNorm();
        return std::sqrt(squared);
    }

    double endpointDistanceSum(const Eigen::Vector3d *a, const Eigen::Vector3d *b, std::size_t n)
    {
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            sum += (a[i] - b[i]).norm();
        return sum;
    }

    double limitPotential(const Robot &robot, const SectionShape *shape, int k)
    {
        double u = 0.0;
        for (std::size_t i = 0; i < robot.size(); ++i)
        {
            const SectionParams &p = robot.section(i);
            if (!JonesLimits(p).contains(shape[i]))
                return kInfinity;
            const double x = 2.0 * (shape[i].s - p.midLength()) / (p.l_max - p.l_min);
            u += std::pow(x, k);
        }
        return u;
    }

    std::unique_ptr<ObstaclePotential> makeClearancePotential(const CollisionWorld &world, ObstacleVariant variant)
    {
        return std::make_unique<ClearancePotential>(world, variant);
    }

    std::unique_ptr<ObstaclePotential> makeThesisPotential(const Scene &scene, ObstacleVariant variant)
    {
        double armRadius = 0.0;
        for (const auto &s : scene.robot.sections())
            armRadius = std::max(armRadius, s.radius);
        std::vector<Axis> axes;
        for (const Obstacle &o : scene.obstacles)
        {
            if (o.type != Obstacle::Type::Cylinder)
                throw InputError(scene.path + ": thesis_compat supports cylinder obstacles only ('" + o.name +
                                 "' is not one)");
            axes.push_back({o.center, o.axis.normalized(), o.radius + armRadius});
        }
        return std::make_unique<ThesisPotential>(std::move(axes), variant);
    }

    void normalisePotentials(std::vector<double> &values)
    {
        double lo = kInfinity, hi = -kInfinity;
        for (double v : values)
            if (std::isfinite(v))
            {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        const double range = hi - lo;
        for (double &v : values)
            if (std::isfinite(v))
                v = range > 0.0 ? (v - lo) / range : 0.0;
    }
} // namespace crplan
