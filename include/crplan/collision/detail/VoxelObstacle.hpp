#pragma once
// An octomap obstacle queried in closed form: its occupied leaves are boxes in the map's frame,
// reached by descending the octree with the capsules' bounds (an inner node's occupancy is the
// maximum of its children's, so a node that is not occupied has no occupied leaf below it).
#include "crplan/collision/detail/ObstacleModel.hpp"
#include "crplan/scene/Scene.hpp"

#include <memory>

namespace octomap
{
    class OcTree;
    class OcTreeNode;
} // namespace octomap

namespace crplan::detail
{
    class VoxelObstacle : public ObstacleModel
    {
    public:
        /// `obstacle` must be a validated octomap obstacle.
        VoxelObstacle(const Obstacle &obstacle, std::size_t sceneIndex);

        /// No occupied voxel: touches nothing, clearance +inf.
        bool empty() const { return bounds_.isEmpty(); }

        bool touches(BodyQuery &query) const override;
        /// Tests the listed capsules only.
        bool touchesAmong(BodyQuery &query, const std::vector<std::uint32_t> &capsules) const override;
        double clearance(BodyQuery &query, double bound) const override;
        /// Branch and bound that drops a node whose gap is above tolerance.cut(best): far fewer
        /// nodes far from the map (what certifying a motion asks, docs/motion-model.md §4).
        double lowerClearance(BodyQuery &query, double bound, const ClearanceTolerance &tolerance) const override;
        void clearances(BodyQuery &query, double *out) const override;

    private:
        struct Node
        {
            const octomap::OcTreeNode *node;
            Eigen::Vector3d center;
            double half;
        };

        Node root() const;
        Node child(const Node &parent, unsigned i) const;
        bool isLeaf(const Node &n) const;
        bool occupied(const Node &n) const;

        /// Expresses the body in the map's frame and units, sizes the index scratch.
        void toLocal(BodyQuery &query) const;
        /// touches() over the capsules capsule(0 … listed − 1).
        template <class Capsule> bool touchesListed(BodyQuery &query, std::size_t listed, Capsule capsule) const;
        bool touchesBelow(const Node &n, const LocalCapsules &local, const Eigen::AlignedBox3d &around,
                          std::uint32_t *active, std::size_t count, std::size_t stride) const;
        /// The search of lowerClearance, in map units: `best` the least clearance found, `pruned`
        /// the least lower bound of what was dropped.
        struct Nearest
        {
            ClearanceTolerance tolerance;
            double best;
            double pruned;

            double cut() const { return tolerance.cut(best); }
        };
        void nearestBelow(const Node &n, const LocalCapsules &local, const Eigen::AlignedBox3d &around,
                          std::uint32_t *active, std::size_t count, std::size_t stride, Nearest &nearest) const;

        std::shared_ptr<const octomap::OcTree> tree_;
        Eigen::Isometry3d toMap_; ///< world → map frame (before dividing by the scale)
        double scale_;
        Eigen::AlignedBox3d bounds_; ///< world box around the occupied voxels
        std::size_t sceneIndex_;
    };
} // namespace crplan::detail
