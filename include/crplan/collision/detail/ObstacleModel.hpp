#pragma once
// How CollisionWorld queries its obstacles: each model covers one or more scene obstacles and
// answers contact and clearance (docs/potentials.md) against the body of one configuration.
#include "crplan/collision/detail/CapsuleChain.hpp"
#include "crplan/collision/detail/FclBody.hpp"
#include "crplan/core/detail/SampleBatch.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace crplan::detail
{
    /// The body's capsules expressed in a model's own frame and units (e.g. an octomap's metres).
    struct LocalCapsules
    {
        std::vector<Eigen::Vector3d> points; ///< backbone points; capsule k spans points[k], points[k+1]
        std::vector<double> radius;
        std::vector<Eigen::AlignedBox3d> boxes; ///< of capsule k, grown by its radius
    };

    /// Working state of one query, owned by one thread at a time: the body and its FCL mirror.
    struct BodyQuery
    {
        BodyQuery(const Robot &robot, unsigned samplesPerSection)
            : body(robot, samplesPerSection)
            , fcl(body)
        {
        }

        void update(const Robot &robot, const SectionShape *shape)
        {
            body.update(robot, shape);
            fcl.invalidate();
        }

        CapsuleChain body;
        FclBody fcl;
        LocalCapsules local;                ///< scratch for models working in their own frame
        std::vector<std::uint32_t> indices; ///< scratch for models that filter capsules
        std::vector<std::uint32_t> listed;  ///< the capsules a filtered contact test lists (CollisionWorld's)
    };

    /// How far a clearance lower bound may fall short (docs/motion-model.md §4): by at most
    /// `relative` of its excess over `floor` (a margin), so it is above the floor exactly when the
    /// true clearance is. relative = 0: exact.
    struct ClearanceTolerance
    {
        double floor{0.0};
        double relative{0.0};

        /// Below this a candidate must still be searched, once `best` is known.
        double cut(double best) const { return best <= floor ? best : floor + (best - floor) / (1.0 + relative); }
    };

    class ObstacleModel
    {
    public:
        virtual ~ObstacleModel() = default;

        /// Some capsule comes within its radius of an obstacle (clearance 0).
        virtual bool touches(BodyQuery &query) const = 0;
        /// touches() where the capsules not listed in `capsules` are known to be clear of this
        /// model's octomaps and meshes: a model may test only the listed ones (by default it
        /// tests them all), and the answer is touches()' (CollisionWorld::inCollision's filter).
        virtual bool touchesAmong(BodyQuery &query, const std::vector<std::uint32_t> &capsules) const
        {
            (void)capsules;
            return touches(query);
        }

        /// min over capsules and covered obstacles of max(0, distance − radius), exact when below
        /// `bound`; any value ≥ `bound` otherwise (lets callers prune).
        virtual double clearance(BodyQuery &query, double bound) const = 0;

        /// A lower bound L on clearance(query, bound): L ≤ the true value, and floor + (L' − floor)/(1 +
        /// relative) ≤ L for L' = clearance(query, bound). Exact (clearance()) unless a model can
        /// prune its search with it.
        virtual double lowerClearance(BodyQuery &query, double bound, const ClearanceTolerance &) const
        {
            return clearance(query, bound);
        }

        /// Each covered obstacle's clearance, written to out[its scene index].
        virtual void clearances(BodyQuery &query, double *out) const = 0;

        /// Whether lowerClearances() is available: the body can then be measured a part at a time.
        virtual bool measuresChains() const { return false; }

        /// For each lane l of `batch`, the capsules between its consecutive points, of radius
        /// `radius` (the section's) plus batch.growth(j, l) (the arc chords' sagitta): lowers out[l · perLane + scene index] of each covered obstacle to its clearance
        /// where that is smaller. Only where measuresChains().
        virtual void lowerClearances(const SampleBatch &, double, double *, std::size_t) const
        {
            throw std::logic_error("this obstacle model measures whole bodies only");
        }
    };
} // namespace crplan::detail
