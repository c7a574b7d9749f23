#pragma once
// The potentials of docs/potentials.md: attractive (eq. 49, 50), joint-limit (eq. 54/55), obstacle (eq. 56/57,
// OBS2 eq. 62) and the per-neighbourhood normalisation (eq. 58-60).
#include "crplan/core/BackboneSampler.hpp"
#include "crplan/collision/CollisionWorld.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace crplan
{
    class SampleBatch; ///< core/detail: a batch of sibling sections' samples, lane by lane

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

    /// eq. 49 / 50 a section at a time: attractivePotential = attractiveFromSum(Σ_i attractiveTerm(p_i, g_i)),
    /// summed in section order.
    double attractiveTerm(const Eigen::Vector3d &point, const Eigen::Vector3d &goal, AttractiveVariant variant);
    double attractiveFromSum(double sum, AttractiveVariant variant);

    /// eq. 55: Σ_i (2(s_i − s_mid,i)/(l_max,i − l_min,i))^k, +inf when a section leaves its limits.
    /// `k` must be a positive even integer. `bends` (optional) are the shapes' bends as the IK gave them.
    double limitPotential(const Robot &robot, const SectionShape *shape, int k, const SectionBend *bends = nullptr);

    /// One section's term of eq. 55 (+inf outside its limits); limitPotential sums them in order.
    double sectionLimitTerm(const SectionParams &params, const SectionShape &shape, int k);
    /// The same with the shape's bend given (as the IK returns it), saving its trigonometry.
    double sectionLimitTerm(const SectionParams &params, const SectionShape &shape, const SectionBend &bend, int k);

    /// The obstacle term U_obs of one configuration; +inf on contact.
    class ObstaclePotential
    {
    public:
        virtual ~ObstaclePotential() = default;
        /// `backbone` is the configuration's body samples (BackboneSampler with m = 16).
        virtual double evaluate(const SectionShape *shape, const Backbone &backbone) const = 0;

        // Optional section-by-section form, so that configurations sharing their first sections
        // share the work on them: U_obs = fromMinima(minima, …) after lowerMinima() over every
        // section in order, the minima starting at +inf. It must equal evaluate().

        /// Whether the section-by-section form is available for bodies sampled with
        /// `samplesPerSection` arc points per section.
        virtual bool sectionwise(unsigned samplesPerSection) const;
        /// Running minima it keeps (one per obstacle, say).
        virtual std::size_t minimaCount() const;
        /// Lowers the minima by one section, for each lane l of `batch` (sections from one base:
        /// point 0 is the previous section's last backbone point, the base origin for section 1,
        /// then the section's samples): lane l's minima are minima[l · minimaCount() …], `radius`
        /// is the section's. clear[l] is false on certain contact: every configuration sharing
        /// lane l's sections is in contact.
        virtual void lowerMinima(const SampleBatch &batch, double radius, double *minima, bool *clear) const;
        /// U_obs from the whole body's minima and the sum of its samples' z (base origin excluded);
        /// `shape` is the configuration's, for a contact the minima cannot settle.
        virtual double fromMinima(const double *minima, double heightSum, std::size_t samples,
                                  const SectionShape *shape) const;
        /// Whether fromMinima uses the height sum (OBS2); when not, callers may pass anything.
        virtual bool usesHeights() const;
    };

    /// eq. 56/57 with d = clearance of the arm's capsule body: Σ_obstacles 1 / clearance_o, +inf
    /// exactly where world.inCollision() (docs/potentials.md §4.4 "Contact": distance fields give
    /// the values, and the verdict where their error bounds settle it); with OBS2 the mean z of
    /// the body samples (base origin excluded) is added.
    std::unique_ptr<ObstaclePotential> makeClearancePotential(const CollisionWorld &world, ObstacleVariant variant);

    /// The thesis' own code (docs/planners.md §3 "thesis compatibility"): body = the sample points only,
    /// d_j = distance from sample j to each cylinder's axis, contact when min_j d_j − 1e-6 ≤
    /// cylinder radius + arm radius + the world's safety margin, U_obs = Σ_cylinders 1 / min_j d_j
    /// (+ mean z for OBS2).
    /// The cylinders and the arm radius are the world's obstacles() and robot(); the world's body
    /// options play no part. Throws InputError when the world has obstacles other than cylinders.
    std::unique_ptr<ObstaclePotential> makeThesisPotential(const CollisionWorld &world, ObstacleVariant variant);

    /// eq. 58-60's range of one potential over a neighbourhood: the least and greatest finite value.
    struct PotentialRange
    {
        double lo{std::numeric_limits<double>::infinity()};
        double hi{-std::numeric_limits<double>::infinity()};

        void include(double value)
        {
            if (std::isfinite(value))
            {
                lo = std::min(lo, value);
                hi = std::max(hi, value);
            }
        }
        /// (U − min)/(max − min) for a finite value; 0 on a plateau.
        double normalised(double value) const
        {
            const double range = hi - lo;
            return range > 0.0 ? (value - lo) / range : 0.0;
        }
    };

    /// eq. 58-60 in place: finite values map to (U − min)/(max − min) over the finite ones;
    /// infinite values stay infinite; a plateau (max = min) maps to 0, so that term does not
    /// discriminate among the candidates.
    void normalisePotentials(std::vector<double> &values);
} // namespace crplan
