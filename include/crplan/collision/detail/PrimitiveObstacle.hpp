#pragma once
// A cylinder (finite or infinite), box, sphere or capsule queried in closed form through the
// segment distances of AnalyticDistance.hpp: the fast exact path for primitive obstacles.
#include "crplan/collision/detail/ObstacleModel.hpp"
#include "crplan/core/detail/SampleBatch.hpp"
#include "crplan/scene/Scene.hpp"

#include <cstdint>

namespace crplan::detail
{
    class PrimitiveObstacle : public ObstacleModel
    {
    public:
        /// `obstacle` must be validated and of a primitive type (not mesh or octomap).
        PrimitiveObstacle(const Obstacle &obstacle, std::size_t sceneIndex);

        static bool handles(Obstacle::Type type);

        /// Distance from segment [a, b] (world) to the solid; 0 when they meet.
        double distance(const Eigen::Vector3d &a, const Eigen::Vector3d &b) const;

        bool touches(BodyQuery &query) const override;
        double clearance(BodyQuery &query, double bound) const override;
        void clearances(BodyQuery &query, double *out) const override;
        bool measuresChains() const override { return true; }
        void lowerClearances(const SampleBatch &batch, double radius, double *out, std::size_t perLane) const override;

    private:
        /// Coordinates (u, v) across a cylinder's axis (its frame's x and y: the axis is the
        /// origin) of the point (x, y, z), for `double` and for Lanes4.
        template <class T>
        void across(const T &x, const T &y, const T &z, T &u, T &v) const
        {
            u = across_(0, 0) * x + across_(0, 1) * y + across_(0, 2) * z + across_(0, 3);
            v = across_(1, 0) * x + across_(1, 1) * y + across_(1, 2) * z + across_(1, 3);
        }
        /// Least squared distance from an infinite cylinder's axis to the segments of each lane of
        /// `batch` that end at points first … end − 1 (+inf when there are none).
        void chainAxisDistanceSquared(const SampleBatch &batch, std::size_t first, std::size_t end,
                                      double *squared) const;
        /// One point of each lane of a SampleBatch in the obstacle's frame: [coordinate][lane].
        using LocalPoints = double[3][SampleBatch::kMaxLanes];
        /// Point j of each (padded) lane of `batch`, in the obstacle's frame.
        void toLocal(const SampleBatch &batch, std::size_t j, LocalPoints &local) const;
        /// Bit l set for each lane l whose capsule of radius radii[l] from a[·][l] to b[·][l]
        /// (obstacle frame) may clear the obstacle by less than best[l].
        std::uint32_t gapMask(const LocalPoints &a, const LocalPoints &b, std::size_t paddedLanes, const double *radii,
                              const double *best) const;

        Obstacle::Type type_;
        bool infinite_;
        Eigen::Isometry3d toLocal_; ///< world → the obstacle's frame
        Eigen::Matrix<double, 2, 4> across_; ///< toLocal_'s x and y rows
        Eigen::Vector3d center_, a_, b_, half_;
        double radius_, halfLength_;
        Eigen::Vector3d localHalf_; ///< the solid's box in its own frame, half extents
        Eigen::AlignedBox3d bounds_;
        std::size_t sceneIndex_;
    };
} // namespace crplan::detail
