#include "crplan/base/EndpointStateSpace.hpp"

#include "crplan/core/BendingVector.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>

#include <algorithm>
#include <numeric>
#include <sstream>

namespace crplan
{
    namespace
    {
        using ompl::base::State;

        double *valuesOf(State *state)
        {
            return state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        }

        const double *valuesOf(const State *state)
        {
            return state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        }

        ompl::base::RealVectorBounds reachBox(const Robot &robot, MotionMode motion)
        {
            const unsigned int perSection = motion == MotionMode::PlanarYZ ? 2 : 3;
            ompl::base::RealVectorBounds bounds(perSection * robot.size());
            for (unsigned int k = 0; k < bounds.low.size(); ++k)
            {
                // Planar coordinates are base-frame (y, z), centred on the base origin by definition.
                const double centre = motion == MotionMode::PlanarYZ ? 0.0 : robot.base().translation()[k % 3];
                bounds.low[k] = centre - robot.reach();
                bounds.high[k] = centre + robot.reach();
            }
            return bounds;
        }

        /// Samples shapes with the shape space's sampler and maps them to end-points (see the header).
        /// Shapes IK would not give back are redrawn, up to kAttempts times; after that (only for
        /// robots whose limits lie mostly beyond θ = 2π) the curvatures of the last draw are capped
        /// just below θ = 2π, which keeps them within the limits (κ ∈ [0, κ_max] at fixed s, φ).
        class EndpointStateSampler : public ompl::base::StateSampler
        {
        public:
            explicit EndpointStateSampler(const EndpointStateSpace *space, std::shared_ptr<ShapeStateSpace> shapes)
                : StateSampler(space)
                , space_(space)
                , shapeSampler_(shapes->allocDefaultStateSampler())
                , shape_(shapes)
                , centre_(shapes)
            {
            }

            void sampleUniform(State *state) override
            {
                sample(state, [this] { shapeSampler_->sampleUniform(shape_.get()); });
            }

            void sampleUniformNear(State *state, const State *near, double distance) override
            {
                if (!centreFrom(near))
                    return sampleUniform(state);
                sample(state,
                       [this, distance] { shapeSampler_->sampleUniformNear(shape_.get(), centre_.get(), distance); });
            }

            void sampleGaussian(State *state, const State *mean, double stdDev) override
            {
                if (!centreFrom(mean))
                    return sampleUniform(state);
                sample(state, [this, stdDev] { shapeSampler_->sampleGaussian(shape_.get(), centre_.get(), stdDev); });
            }

        private:
            static constexpr int kAttempts = 100;
            static constexpr double kFallbackTheta = 0.999 * 2.0 * M_PI;

            bool centreFrom(const State *state)
            {
                return space_->toShapeState(state, centre_.get()) == IkFailure::None;
            }

            bool recoverable() const
            {
                for (std::size_t i = 0; i < space_->robot().size(); ++i)
                    if (!EndpointStateSpace::ikRecovers(shape_->section(i)))
                        return false;
                return true;
            }

            template <class Draw> void sample(State *state, const Draw &draw)
            {
                draw();
                for (int attempt = 1; attempt < kAttempts && !recoverable(); ++attempt)
                    draw();
                if (!recoverable())
                    capBelowFullTurn();
                space_->fromShapeState(shape_.get(), state);
            }

            void capBelowFullTurn()
            {
                for (std::size_t i = 0; i < space_->robot().size(); ++i)
                {
                    SectionShape section = shape_->section(i);
                    section.kappa = std::min(section.kappa, kFallbackTheta / section.s);
                    shape_->setSection(i, section);
                }
            }

            const EndpointStateSpace *space_;
            ompl::base::StateSamplerPtr shapeSampler_;
            ompl::base::ScopedState<ShapeStateSpace> shape_;
            ompl::base::ScopedState<ShapeStateSpace> centre_;
        };
    } // namespace

    EndpointStateSpace::EndpointStateSpace(Robot robot, MotionMode motion)
        : RealVectorStateSpace(static_cast<unsigned int>((motion == MotionMode::PlanarYZ ? 2 : 3) * robot.size()))
        , shapeSpace_(std::make_shared<ShapeStateSpace>(std::move(robot), motion))
    {
        setName("Endpoint" + getName());
        setBounds(reachBox(this->robot(), motion));
    }

    void EndpointStateSpace::toEndpoints(const State *state, Eigen::Vector3d *out) const
    {
        const double *values = valuesOf(state);
        for (std::size_t i = 0; i < robot().size(); ++i)
        {
            if (motionMode() == MotionMode::PlanarYZ)
                out[i] = robot().base() * Eigen::Vector3d(0.0, values[2 * i], values[2 * i + 1]);
            else
                out[i] = Eigen::Vector3d(values[3 * i], values[3 * i + 1], values[3 * i + 2]);
        }
    }

    Points EndpointStateSpace::toEndpoints(const State *state) const
    {
        Points out(robot().size());
        toEndpoints(state, out.data());
        return out;
    }

    void EndpointStateSpace::fromEndpoints(const Eigen::Vector3d *endpoints, State *state) const
    {
        double *values = valuesOf(state);
        for (std::size_t i = 0; i < robot().size(); ++i)
        {
            if (motionMode() == MotionMode::PlanarYZ)
            {
                const Eigen::Vector3d local = robot().base().inverse() * endpoints[i];
                if (!(std::abs(local.x()) <= planarTolerance()))
                {
                    std::ostringstream msg;
                    msg << "planar end-point state: end-point " << i << " has x = " << local.x()
                        << " cm in the base frame (must lie in the base YZ plane)";
                    throw InputError(msg.str());
                }
                values[2 * i] = local.y();
                values[2 * i + 1] = local.z();
            }
            else
                for (int k = 0; k < 3; ++k)
                    values[3 * i + k] = endpoints[i][k];
        }
    }

    void EndpointStateSpace::fromEndpoints(const Points &endpoints, State *state) const
    {
        if (endpoints.size() != robot().size())
            throw InputError("end-point state: " + std::to_string(endpoints.size()) + " end-points given for a " +
                             std::to_string(robot().size()) + "-section robot");
        fromEndpoints(endpoints.data(), state);
    }

    void EndpointStateSpace::fromShape(const SectionShape *shape, State *state) const
    {
        Points endpoints(robot().size());
        forwardKinematics(robot(), shape, endpoints.data());
        fromEndpoints(endpoints.data(), state);
    }

    void EndpointStateSpace::fromShape(const Shape &shape, State *state) const
    {
        if (shape.size() != robot().size())
            throw InputError("end-point state: " + std::to_string(shape.size()) + " section shapes given for a " +
                             std::to_string(robot().size()) + "-section robot");
        fromShape(shape.data(), state);
    }

    IkFailure EndpointStateSpace::toShape(const State *state, SectionShape *out, std::size_t *failedSection,
                                          const SectionShape *previous) const
    {
        const Points endpoints = toEndpoints(state);
        const IkFailure failure = inverseKinematics(robot(), endpoints.data(), out, failedSection, previous);
        if (failure == IkFailure::None && motionMode() == MotionMode::PlanarYZ)
            // IK recovers φ = atan2(y, x) with x at rounding level; snap it to the plane's ±π/2.
            for (std::size_t i = 0; i < robot().size(); ++i)
                out[i] = fromBendingVector(out[i].s, bendingVector(out[i], motionMode()), motionMode(), out[i].phi);
        return failure;
    }

    Shape EndpointStateSpace::toShape(const State *state) const
    {
        Shape shape(robot().size());
        std::size_t failed = 0;
        const IkFailure failure = toShape(state, shape.data(), &failed);
        if (failure != IkFailure::None)
            throw IkError(failure, failed);
        return shape;
    }

    void EndpointStateSpace::fromShapeState(const State *shapeState, State *state) const
    {
        fromShape(shapeSpace_->toShape(shapeState).data(), state);
    }

    IkFailure EndpointStateSpace::toShapeState(const State *state, State *shapeState, std::size_t *failedSection) const
    {
        Shape shape(robot().size());
        const IkFailure failure = toShape(state, shape.data(), failedSection);
        if (failure == IkFailure::None)
            shapeSpace_->fromShape(shape, shapeState);
        return failure;
    }

    ompl::base::StateSamplerPtr EndpointStateSpace::allocDefaultStateSampler() const
    {
        return std::make_shared<EndpointStateSampler>(this, shapeSpace_);
    }

    void EndpointStateSpace::registerProjections()
    {
        std::vector<unsigned int> tip(valuesPerSection());
        std::iota(tip.begin(), tip.end(), getDimension() - valuesPerSection());
        registerDefaultProjection(std::make_shared<ompl::base::RealVectorOrthogonalProjectionEvaluator>(this, tip));
    }
} // namespace crplan
