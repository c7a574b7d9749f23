#pragma once
// Scoring lattice candidates with the total potential of docs/potentials.md (eq. 48), normalised per
// neighbourhood (eq. 58-60).
#include "crplan/potential/EndpointLattice.hpp"
#include "crplan/potential/Potentials.hpp"

#include <vector>

namespace crplan
{
    struct PotentialWeights
    {
        double alpha{1.0};  ///< attractive
        double beta{0.0};   ///< joint limits
        double lambda{0.0}; ///< obstacles
    };

    /// The weights of the thesis' reference run (docs/planners.md): (cos π/16, 0, sin π/16), on the unit sphere.
    PotentialWeights thesisReferenceWeights();

    struct PotentialSettings
    {
        PotentialWeights weights;
        AttractiveVariant attractive{AttractiveVariant::Eq49};
        ObstacleVariant obstacle{ObstacleVariant::Obs1};
        int k{2}; ///< eq. 55 exponent, positive and even
        IkVariant ik{IkVariant::HalfAngle}; ///< Thesis in thesis_compat mode (docs/planners.md)
    };

    /// One evaluated configuration.
    struct Candidate
    {
        Points xyz;
        Shape shape;
        bool valid{false}; ///< IK solved, within limits, no contact
        double attractive{0.0}, limit{0.0}, obstacle{0.0};
        double total{0.0}; ///< normalised weighted sum; +inf when invalid
    };

    class PotentialField
    {
    public:
        /// `obstacle` must outlive the field.
        PotentialField(const Robot &robot, Points goal, const ObstaclePotential &obstacle, PotentialSettings settings,
                       unsigned samplesPerSection = 16);

        const Robot &robot() const { return robot_; }
        const Points &goal() const { return goal_; }
        const PotentialSettings &settings() const { return settings_; }
        const ObstaclePotential &obstacle() const { return obstacle_; }
        const BackboneSampler &sampler() const { return sampler_; }
        IkOptions ikOptions() const;

        /// Raw terms of the configuration `out.xyz` (IK from it, φ of straight sections from
        /// `previous`). Invalid configurations get infinite limit and obstacle terms (the
        /// attractive term is always computed).
        void evaluate(const SectionShape *previous, Candidate &out) const;

        /// eq. 58-60 over the valid candidates, then eq. 48 into each candidate's total.
        void score(std::vector<Candidate> &candidates) const;

        /// Goal test of docs/planners.md: Σ_i ‖p_i − g_i‖.
        double goalDistance(const Points &xyz) const;

    private:
        const Robot &robot_;
        Points goal_;
        const ObstaclePotential &obstacle_;
        PotentialSettings settings_;
        BackboneSampler sampler_;
    };
} // namespace crplan
