#pragma once
// OMPL state space over per-section shape (s, κ, φ) (docs/kinematics.md §1), with the Jones-limit-aware
// sampler and the motion model's interpolation (docs/motion-model.md §1: actuator lengths or the bending vector linear).
//
// Bounds: s ∈ [l_min, l_max], κ ∈ [0, JonesLimits::kappaBound()], φ ∈ [−π, π) (SO(2)); planar
// (MotionMode::PlanarYZ) states have φ ∈ {−π/2, +π/2}, i.e. a signed curvature in the base YZ plane.
// The Jones limits themselves are a validity constraint, not bounds: only the samplers honour them.
//
// Metric: per section the Euclidean distance of (s, w·κ cos φ, w·κ sin φ) with w = s_mid²/2 (cm²),
// since a section of length s bent by a small κ moves its end-point sideways by about s²κ/2; then
// the Euclidean norm over sections (the same formula in both modes). It is a true metric on shapes:
// states at κ = 0 that differ only in φ are the same straight shape, at distance 0, and equalStates()
// calls them equal.
#include "crplan/core/ActuatorInterpolation.hpp"
#include "crplan/core/JonesLimits.hpp"
#include "crplan/core/Kinematics.hpp"
#include "crplan/core/Robot.hpp"
#include "crplan/base/ShapeSampling.hpp"

#include <Eigen/Core>
#include <ompl/base/StateSpace.h>

#include <string>
#include <vector>

namespace crplan
{
    class ShapeStateSpace : public ompl::base::StateSpace
    {
    public:
        /// values[3i .. 3i+2] = (s, κ, φ) of section i. Planar mode keeps φ ∈ {−π/2, +π/2}.
        class StateType : public ompl::base::State
        {
        public:
            double *values{nullptr};

            SectionShape section(std::size_t i) const { return {values[3 * i], values[3 * i + 1], values[3 * i + 2]}; }
            void setSection(std::size_t i, const SectionShape &shape)
            {
                values[3 * i] = shape.s;
                values[3 * i + 1] = shape.kappa;
                values[3 * i + 2] = shape.phi;
            }
        };

        /// The space's name is "Shape" followed by OMPL's unique space number.
        explicit ShapeStateSpace(Robot robot, MotionMode motion = MotionMode::Spatial);

        const Robot &robot() const { return robot_; }
        MotionMode motionMode() const { return motion_; }

        /// How interpolate() moves between states (the motion model, docs/motion-model.md §1);
        /// ActuatorLengths unless set, as a scene's default. Set it before planning.
        void setInterpolation(ShapeInterpolation interpolation) { interpolation_ = interpolation; }
        ShapeInterpolation interpolation() const { return interpolation_; }

        /// State ↔ shapes (robot().size() entries). Plain copies: no bounds or limits are applied.
        void toShape(const ompl::base::State *state, SectionShape *out) const;
        Shape toShape(const ompl::base::State *state) const;
        void fromShape(const SectionShape *shape, ompl::base::State *state) const;
        void fromShape(const Shape &shape, ompl::base::State *state) const { fromShape(shape.data(), state); }

        /// w_i = s_mid²/2 of section i: the metric's length scale for the bending vector (cm²).
        double bendingWeight(std::size_t section) const { return sections_[section].weight; }
        /// The Jones limits of section i.
        const JonesLimits &limits(std::size_t section) const { return sections_[section].limits; }

        // ompl::base::StateSpace
        unsigned int getDimension() const override; ///< 3n; planar 2n (φ is a sign there)
        double getMaximumExtent() const override;
        /// Volume of the bounds in the metric's coordinates: per section (l_max − l_min)·π(w·κ_bound)²,
        /// planar (l_max − l_min)·2w·κ_bound.
        double getMeasure() const override;
        /// Clamps s and κ, folds a negative κ into φ + π, wraps φ; planar: projects onto the YZ plane.
        /// States within bounds are left bit-for-bit unchanged.
        void enforceBounds(ompl::base::State *state) const override;
        bool satisfiesBounds(const ompl::base::State *state) const override;
        void copyState(ompl::base::State *destination, const ompl::base::State *source) const override;
        double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;
        /// s and (κ cos φ, κ sin φ) equal within 2ε per coordinate, as RealVectorStateSpace compares.
        bool equalStates(const ompl::base::State *state1, const ompl::base::State *state2) const override;
        /// The motion model's interpolateShape (docs/motion-model.md §1): by default every actuator
        /// length linear, so every edge between limit-valid states stays within the limits (planar:
        /// projected onto the plane); with ShapeInterpolation::BendingVector docs/path-measures.md's
        /// s and (κ cos φ, κ sin φ) linear in t, which can leave the limits where s changes
        /// (motion-model.md §2). t = 0 and 1 give the ends; `state` may alias `from` or `to`. The
        /// distance is the same for both.
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override;
        unsigned int getSerializationLength() const override;
        void serialize(void *serialization, const ompl::base::State *state) const override;
        void deserialize(ompl::base::State *state, const void *serialization) const override;
        /// Every draw is within the Jones limits. Uniform: crplan::sampleSection. Near / Gaussian:
        /// per section, up to 16 perturbations of (s, w·b) (uniform in a box of half-width `distance`,
        /// or N(0, stdDev)) until one is within the limits, else the centre clamped into them.
        ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
        ompl::base::State *allocState() const override;
        void freeState(ompl::base::State *state) const override;
        /// The 3n stored values in order (also in planar mode, where φ is one of ±π/2).
        double *getValueAddressAtIndex(ompl::base::State *state, unsigned int index) const override;
        using ompl::base::StateSpace::getValueAddressAtIndex;
        void printState(const ompl::base::State *state, std::ostream &out) const override;
        void printSettings(std::ostream &out) const override;
        /// Default projection: the tip's world position by forward kinematics (planar: its (y, z) in
        /// the base frame), in cells of 1/20 of the reach box.
        void registerProjections() override;

    private:
        struct SectionData
        {
            JonesLimits limits;
            double kappaBound;
            double weight;
        };

        std::size_t valueCount() const { return 3 * robot_.size(); }
        Eigen::Vector2d bending(const SectionShape &shape) const;

        Robot robot_;
        MotionMode motion_;
        std::vector<SectionData> sections_;
        ShapeInterpolation interpolation_{ShapeInterpolation::ActuatorLengths};
    };

    /// `space` as a ShapeStateSpace; throws InputError naming `user` when it is another space.
    const ShapeStateSpace &requireShapeStateSpace(const ompl::base::StateSpace &space, const std::string &user);
} // namespace crplan
