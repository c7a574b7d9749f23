#pragma once
// OMPL state space over per-section shape (s, κ, φ) (SPEC §1), with the Jones-limit-aware
// sampler and the interpolation of SPEC §8 (s linear, (κ cos φ, κ sin φ) linear).
#include "crplan/Kinematics.hpp"
#include "crplan/Robot.hpp"
#include "crplan/ShapeSampling.hpp"

#include <ompl/base/StateSpace.h>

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

        explicit ShapeStateSpace(Robot robot, Motion motion = Motion::Spatial);

        const Robot &robot() const { return robot_; }
        Motion motion() const { return motion_; }

        /// State ↔ shapes (robot().size() entries).
        void toShape(const ompl::base::State *state, SectionShape *out) const;
        Shape toShape(const ompl::base::State *state) const;
        void fromShape(const SectionShape *shape, ompl::base::State *state) const;
        void fromShape(const Shape &shape, ompl::base::State *state) const { fromShape(shape.data(), state); }

        // ompl::base::StateSpace (implemented in src/ShapeStateSpace.cpp)
        // ...

    private:
        Robot robot_;
        Motion motion_;
    };
}  // namespace crplan
