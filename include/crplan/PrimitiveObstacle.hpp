#pragma once
// A cylinder (finite or infinite), box, sphere or capsule queried in closed form through the
// segment distances of AnalyticDistance.hpp: the fast exact path for primitive obstacles.
#include "crplan/ObstacleModel.hpp"
#include "crplan/Scene.hpp"

namespace crplan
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
        /// Coordinates across a cylinder's axis (its frame's x and y): the axis is the origin.
        Eigen::Vector2d across(const Eigen::Vector3d &p) const { return across_ * p.homogeneous(); }
        /// Least squared distance from an infinite cylinder's axis to each lane's chain of `batch`.
        void chainAxisDistanceSquared(const SampleBatch &batch, double *squared) const;

        Obstacle::Type type_;
        bool infinite_;
        Eigen::Isometry3d toLocal_; ///< world → the obstacle's frame
        Eigen::Matrix<double, 2, 4> across_; ///< toLocal_'s x and y rows
        Eigen::Vector3d center_, a_, b_, half_;
        double radius_, halfLength_;
        Eigen::AlignedBox3d bounds_;
        std::size_t sceneIndex_;
    };
} // namespace crplan
