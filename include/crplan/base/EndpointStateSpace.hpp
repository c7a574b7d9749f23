#pragma once
// OMPL state space over the section end-points Q^XYZ (docs/kinematics.md §2-3): robot-aware (base pose included),
// Euclidean, linearly interpolated, with a sampler that only produces limit-valid configurations.
//
// Spatial: values[3i .. 3i+2] = world (x, y, z) of section i's arc end; bounds: the box of half-width
// robot.reach() around the base origin. Planar (MotionMode::PlanarYZ): every end-point lies in the base
// YZ plane (x = 0 in the base frame), so values[2i .. 2i+1] = (y, z) of section i in the base frame
// (dimension 2n), converted to world coordinates on the way out; bounds [−reach, reach]².
#include "crplan/base/ShapeStateSpace.hpp"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>

namespace crplan
{
    class EndpointStateSpace : public ompl::base::RealVectorStateSpace
    {
    public:
        /// The space's name is "Endpoint" followed by OMPL's unique space number.
        explicit EndpointStateSpace(Robot robot, MotionMode motion = MotionMode::Spatial);

        const Robot &robot() const { return shapeSpace_->robot(); }
        MotionMode motionMode() const { return shapeSpace_->motionMode(); }
        /// A shape space over the same robot and motion: the one the sampler perturbs in, and whose
        /// state layout the *ShapeState conversions read and write.
        const ShapeStateSpace &shapeSpace() const { return *shapeSpace_; }

        /// Stored values per section: 3, or 2 when planar.
        unsigned int valuesPerSection() const { return motionMode() == MotionMode::PlanarYZ ? 2 : 3; }

        /// State ↔ world end-points (robot().size() entries). Planar: fromEndpoints throws
        /// InputError when a point is more than planarTolerance() off the base YZ plane.
        void toEndpoints(const ompl::base::State *state, Eigen::Vector3d *out) const;
        Points toEndpoints(const ompl::base::State *state) const;
        void fromEndpoints(const Eigen::Vector3d *endpoints, ompl::base::State *state) const;
        void fromEndpoints(const Points &endpoints, ompl::base::State *state) const;
        static constexpr double planarTolerance() { return 1e-9; } ///< cm

        /// Shape → state by forward kinematics (docs/kinematics.md §2-3).
        void fromShape(const SectionShape *shape, ompl::base::State *state) const;
        void fromShape(const Shape &shape, ompl::base::State *state) const;

        /// State → shape by inverse kinematics (docs/kinematics.md §4); returns the first failure (and its section)
        /// with `out` unusable from that section on. Planar results have φ = ±π/2 (signed curvature).
        /// `previous` (optional) supplies φ for straight sections. Limits are not checked.
        IkFailure toShape(const ompl::base::State *state, SectionShape *out, std::size_t *failedSection = nullptr,
                          const SectionShape *previous = nullptr) const;
        /// Throwing form: IkError names the section and the reason.
        Shape toShape(const ompl::base::State *state) const;

        /// Whether IK gives this section back: its subtended angle θ = s·κ is below 2π (docs/kinematics.md §4's
        /// range). The Jones limits allow more (OctArm's tip curls up to ~8 rad); such a section's
        /// end-point is that of (s − 2π/κ, κ, φ).
        static bool ikRecovers(const SectionShape &section) { return section.theta() < 2.0 * M_PI; }

        /// Between this space's states and states of a ShapeStateSpace over the same robot.
        void fromShapeState(const ompl::base::State *shapeState, ompl::base::State *state) const;
        IkFailure toShapeState(const ompl::base::State *state, ompl::base::State *shapeState,
                               std::size_t *failedSection = nullptr) const;

        // ompl::base::StateSpace (the rest is RealVectorStateSpace's)
        /// Draws a shape within the Jones limits that IK recovers (ikRecovers) and maps it by FK; near
        /// and Gaussian variants perturb the IK of the centre in shape space (ShapeStateSpace's
        /// sampler), falling back to a uniform draw where the centre has no IK solution.
        ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
        /// Default projection: the tip's stored coordinates (world xyz; planar base-frame yz).
        void registerProjections() override;

    private:
        std::shared_ptr<ShapeStateSpace> shapeSpace_;
    };
} // namespace crplan
