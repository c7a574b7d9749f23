#pragma once
// The potentials of SPEC §5: attractive (eq. 49, 50), joint-limit (eq. 54/55), obstacle (eq. 56/57,
// OBS2 eq. 62) and the per-neighbourhood normalisation (eq. 58-60).
#include "crplan/BackboneSampler.hpp"
#include "crplan/CollisionWorld.hpp"
#include "crplan/Scene.hpp"

#include <memory>
#include <string>
#include <vector>

namespace crplan
{
    enum class AttractiveVariant
    {
        Eq49, ///< ‖Q − Q_goal‖ over the 3n-vector
        Eq50  ///< Σ_i ‖p_i − g_i‖
    };

    enum class ObstacleVariant
    {
        Obs1, ///< eq. 56/57
        Obs2  ///< eq. 62: OBS1 plus the mean z of the body samples
    };

    AttractiveVariant parseAttractiveVariant(const std::string &name); ///< "eq49" | "eq50"
    ObstacleVariant parseObstacleVariant(const std::string &name);     ///< "obs1" | "obs2"

    /// eq. 49 / eq. 50 between end-point sets of equal size.
    double attractivePotential(const Eigen::Vector3d *points, const Eigen::Vector3d *goal, std::size_t n,
                               AttractiveVariant variant);

    /// eq. 55: Σ_i (2(s_i − s_mid,i)/(l_max,i − l_min,i))^k, +inf when a section leaves its limits.
    /// `k` must be a positive even integer.
    double limitPotential(const Robot &robot, const SectionShape *shape, int k);

    /// Sum over sections of end-point distances (the goal test of SPEC §6).
    double endpointDistanceSum(const Eigen::Vector3d *a, const Eigen::Vector3d *b, std::size_t n);

    /// The obstacle term U_obs of one configuration; +inf on contact.
    class ObstaclePotential
    {
    public:
        virtual ~ObstaclePotential() = default;
        /// `backbone` is the configuration's body samples (BackboneSampler with m = 16).
        virtual double evaluate(const SectionShape *shape, const Backbone &backbone) const = 0;
    };

    /// eq. 56/57 with d = clearance of the arm's capsule body: Σ_obstacles 1 / clearance_o;
    /// with OBS2 the mean z of the body samples (base origin excluded) is added.
    std::unique_ptr<ObstaclePotential> makeClearancePotential(const CollisionWorld &world, ObstacleVariant variant);

    /// The thesis' own code (SPEC §6 "thesis compatibility"): body = the sample points only,
    /// d_j = distance from sample j to each cylinder's axis, contact when min_j d_j − 1e-6 ≤
    /// cylinder radius + arm radius, U_obs = Σ_cylinders 1 / min_j d_j (+ mean z for OBS2).
    /// Throws InputError when the scene has obstacles other than cylinders.
    std::unique_ptr<ObstaclePotential> makeThesisPotential(const Scene &scene, ObstacleVariant variant);

    /// eq. 58-60 in place: finite values map to (U − min)/(max − min) over the finite ones;
    /// infinite values stay infinite; a plateau (max = min) maps to 0, so that term does not
    /// discriminate among the candidates.
    void normalisePotentials(std::vector<double> &values);
} // namespace crplan
