#include "crplan/base/ShapeStateSpace.hpp"

#include "crplan/core/BendingVector.hpp"
#include "crplan/core/Error.hpp"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/tools/config/MagicConstants.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <ostream>

namespace crplan
{
    namespace
    {
        using ompl::base::State;

        constexpr double kEqualTolerance = 2.0 * std::numeric_limits<double>::epsilon();
        constexpr double kBoundsTolerance = std::numeric_limits<double>::epsilon();

        const ShapeStateSpace::StateType *asShape(const State *state)
        {
            return static_cast<const ShapeStateSpace::StateType *>(state);
        }

        ShapeStateSpace::StateType *asShape(State *state)
        {
            return static_cast<ShapeStateSpace::StateType *>(state);
        }

        bool phiWithinBounds(double phi, MotionMode motion)
        {
            return motion == MotionMode::PlanarYZ ? std::abs(phi) == M_PI / 2.0 : phi >= -M_PI && phi < M_PI;
        }

        /// Where a perturbation that found nothing valid falls back to: a valid centre itself; else the
        /// centre in canonical form (κ >= 0, φ wrapped, planar) clamped along s, then along κ at fixed
        /// (s, φ) into the limits (docs/jones-limits.md); a non-finite centre gets a fresh uniform draw.
        SectionShape fallback(const JonesLimits &limits, const SectionShape &centre, MotionMode motion, ompl::RNG &rng)
        {
            if (limits.contains(centre) && phiWithinBounds(centre.phi, motion))
                return centre;
            if (!std::isfinite(centre.s) || !std::isfinite(centre.kappa) || !std::isfinite(centre.phi))
                return sampleSection(limits, rng, motion);
            SectionShape shape = fromBendingVector(centre.s, bendingVector(centre, motion), motion, centre.phi);
            const SectionParams &p = limits.params();
            shape.s = std::clamp(shape.s, p.lMin, p.lMax);
            shape.kappa = std::min(shape.kappa, std::max(0.0, limits.kappaMax(shape.s, shape.phi)));
            return shape;
        }

        /// Draws only shapes within the Jones limits. Uniform: crplan::sampleSection. Near and Gaussian
        /// perturb each section in the metric's coordinates (s, w·b) — uniform in a box of half-width
        /// `distance` per coordinate like RealVectorStateSampler, or N(0, stdDev) per coordinate — and
        /// keep the first of kAttempts draws that lies within the limits (so near samples are uniform
        /// over box ∩ limits). If none does, the section falls back to the centre's (see fallback()):
        /// a valid centre is kept as is, so near samples of a valid centre never leave the box.
        class ShapeStateSampler : public ompl::base::StateSampler
        {
        public:
            explicit ShapeStateSampler(const ShapeStateSpace *space)
                : StateSampler(space)
                , space_(space)
            {
            }

            void sampleUniform(State *state) override
            {
                auto *out = asShape(state);
                for (std::size_t i = 0; i < space_->robot().size(); ++i)
                    out->setSection(i, sampleSection(space_->limits(i), rng_, space_->motionMode()));
            }

            void sampleUniformNear(State *state, const State *near, double distance) override
            {
                perturb(state, near,
                        [this, distance](double scale)
                        { return rng_.uniformReal(-distance * scale, distance * scale); });
            }

            void sampleGaussian(State *state, const State *mean, double stdDev) override
            {
                perturb(state, mean, [this, stdDev](double scale) { return rng_.gaussian(0.0, stdDev * scale); });
            }

        private:
            static constexpr int kAttempts = 16;

            /// `offset(scale)` draws one coordinate's offset, `scale` converting metric units to it.
            template <class Offset> void perturb(State *state, const State *centre, const Offset &offset)
            {
                const MotionMode motion = space_->motionMode();
                for (std::size_t i = 0; i < space_->robot().size(); ++i)
                {
                    // Read before writing: `state` may alias `centre`.
                    const SectionShape around = asShape(centre)->section(i);
                    const Eigen::Vector2d bending = bendingVector(around, motion);
                    const double bendingScale = 1.0 / space_->bendingWeight(i);
                    const JonesLimits &limits = space_->limits(i);
                    SectionShape chosen{};
                    bool found = false;
                    for (int attempt = 0; attempt < kAttempts && !found; ++attempt)
                    {
                        Eigen::Vector2d b = bending;
                        if (motion == MotionMode::Spatial)
                            b.x() += offset(bendingScale);
                        b.y() += offset(bendingScale);
                        const SectionShape candidate = fromBendingVector(around.s + offset(1.0), b, motion, around.phi);
                        found = limits.contains(candidate);
                        chosen = candidate;
                    }
                    asShape(state)->setSection(i, found ? chosen : fallback(limits, around, motion, rng_));
                }
            }

            const ShapeStateSpace *space_;
        };

        /// The tip's position by forward kinematics: world (x, y, z), or (y, z) in the base frame when
        /// planar. Something KPIECE, SBL and friends can grid.
        class TipProjection : public ompl::base::ProjectionEvaluator
        {
        public:
            explicit TipProjection(const ShapeStateSpace *space)
                : ProjectionEvaluator(space)
                , shapeSpace_(space)
            {
            }

            unsigned int getDimension() const override { return planar() ? 2 : 3; }

            void defaultCellSizes() override
            {
                const Robot &robot = shapeSpace_->robot();
                const double reach = robot.reach();
                bounds_.resize(getDimension());
                cellSizes_.assign(getDimension(), 2.0 * reach / ompl::magic::PROJECTION_DIMENSION_SPLITS);
                for (unsigned int k = 0; k < getDimension(); ++k)
                {
                    const double centre = planar() ? 0.0 : robot.base().translation()[k];
                    bounds_.low[k] = centre - reach;
                    bounds_.high[k] = centre + reach;
                }
            }

            void project(const State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
            {
                const Robot &robot = shapeSpace_->robot();
                const Points endpoints = forwardKinematics(robot, shapeSpace_->toShape(state));
                if (planar())
                    projection = (robot.base().inverse() * endpoints.back()).tail<2>();
                else
                    projection = endpoints.back();
            }

        private:
            bool planar() const { return shapeSpace_->motionMode() == MotionMode::PlanarYZ; }

            const ShapeStateSpace *shapeSpace_;
        };
    } // namespace

    ShapeStateSpace::ShapeStateSpace(Robot robot, MotionMode motion)
        : robot_(std::move(robot))
        , motion_(motion)
    {
        setName("Shape" + getName());
        sections_.reserve(robot_.size());
        for (const SectionParams &p : robot_.sections())
        {
            const JonesLimits limits(p);
            sections_.push_back({limits, limits.kappaBound(), 0.5 * p.midLength() * p.midLength()});
        }
    }

    void ShapeStateSpace::toShape(const State *state, SectionShape *out) const
    {
        for (std::size_t i = 0; i < robot_.size(); ++i)
            out[i] = asShape(state)->section(i);
    }

    Shape ShapeStateSpace::toShape(const State *state) const
    {
        Shape shape(robot_.size());
        toShape(state, shape.data());
        return shape;
    }

    void ShapeStateSpace::fromShape(const SectionShape *shape, State *state) const
    {
        for (std::size_t i = 0; i < robot_.size(); ++i)
            asShape(state)->setSection(i, shape[i]);
    }

    Eigen::Vector2d ShapeStateSpace::bending(const SectionShape &shape) const
    {
        return bendingVector(shape, motion_);
    }

    unsigned int ShapeStateSpace::getDimension() const
    {
        return static_cast<unsigned int>((motion_ == MotionMode::PlanarYZ ? 2 : 3) * robot_.size());
    }

    double ShapeStateSpace::getMaximumExtent() const
    {
        // Per section: the full s range and the diameter of the |b| <= κ_bound disc (planar: interval).
        double squared = 0.0;
        for (std::size_t i = 0; i < robot_.size(); ++i)
        {
            const SectionParams &p = robot_.section(i);
            const double ds = p.lMax - p.lMin;
            const double db = 2.0 * sections_[i].weight * sections_[i].kappaBound;
            squared += ds * ds + db * db;
        }
        return std::sqrt(squared);
    }

    double ShapeStateSpace::getMeasure() const
    {
        double measure = 1.0;
        for (std::size_t i = 0; i < robot_.size(); ++i)
        {
            const SectionParams &p = robot_.section(i);
            const double radius = sections_[i].weight * sections_[i].kappaBound;
            const double bendingMeasure = motion_ == MotionMode::PlanarYZ ? 2.0 * radius : M_PI * radius * radius;
            measure *= (p.lMax - p.lMin) * bendingMeasure;
        }
        return measure;
    }

    void ShapeStateSpace::enforceBounds(State *state) const
    {
        auto *out = asShape(state);
        for (std::size_t i = 0; i < robot_.size(); ++i)
        {
            SectionShape shape = out->section(i);
            if (shape.kappa < 0.0)
            {
                // (−κ, φ) bends the same way as (κ, φ + π).
                shape.kappa = -shape.kappa;
                shape.phi += M_PI;
            }
            shape.phi = wrapAngle(shape.phi);
            if (motion_ == MotionMode::PlanarYZ && std::abs(shape.phi) != M_PI / 2.0)
                shape = fromBendingVector(shape.s, bending(shape), motion_, shape.phi);
            const SectionParams &p = robot_.section(i);
            shape.s = std::clamp(shape.s, p.lMin, p.lMax);
            shape.kappa = std::min(shape.kappa, sections_[i].kappaBound);
            out->setSection(i, shape);
        }
    }

    bool ShapeStateSpace::satisfiesBounds(const State *state) const
    {
        for (std::size_t i = 0; i < robot_.size(); ++i)
        {
            const SectionShape shape = asShape(state)->section(i);
            const SectionParams &p = robot_.section(i);
            // Written so that NaN fails every test.
            if (!(shape.s >= p.lMin - kBoundsTolerance && shape.s <= p.lMax + kBoundsTolerance &&
                  shape.kappa >= 0.0 && shape.kappa <= sections_[i].kappaBound + kBoundsTolerance &&
                  phiWithinBounds(shape.phi, motion_)))
                return false;
        }
        return true;
    }

    void ShapeStateSpace::copyState(State *destination, const State *source) const
    {
        std::copy_n(asShape(source)->values, valueCount(), asShape(destination)->values);
    }

    double ShapeStateSpace::distance(const State *state1, const State *state2) const
    {
        double squared = 0.0;
        for (std::size_t i = 0; i < robot_.size(); ++i)
        {
            const SectionShape a = asShape(state1)->section(i), b = asShape(state2)->section(i);
            const double ds = a.s - b.s;
            // |b_a − b_b|² by the law of cosines in its cancellation-free form: one sine, not four.
            const double dk = a.kappa - b.kappa, half = std::sin(0.5 * (a.phi - b.phi));
            const double bendingSquared = dk * dk + 4.0 * a.kappa * b.kappa * half * half;
            squared += ds * ds + sections_[i].weight * sections_[i].weight * bendingSquared;
        }
        return std::sqrt(squared);
    }

    bool ShapeStateSpace::equalStates(const State *state1, const State *state2) const
    {
        for (std::size_t i = 0; i < robot_.size(); ++i)
        {
            const SectionShape a = asShape(state1)->section(i), b = asShape(state2)->section(i);
            const Eigen::Vector2d db = bendingVector(a, MotionMode::Spatial) - bendingVector(b, MotionMode::Spatial);
            if (std::abs(a.s - b.s) > kEqualTolerance || db.lpNorm<Eigen::Infinity>() > kEqualTolerance)
                return false;
        }
        return true;
    }

    void ShapeStateSpace::interpolate(const State *from, const State *to, double t, State *state) const
    {
        // Section i of `state` depends only on section i of the inputs, so aliasing is safe.
        for (std::size_t i = 0; i < robot_.size(); ++i)
            asShape(state)->setSection(i, interpolateShape(robot_.section(i), motion_, interpolation_,
                                                           asShape(from)->section(i), asShape(to)->section(i), t));
    }

    unsigned int ShapeStateSpace::getSerializationLength() const
    {
        return static_cast<unsigned int>(valueCount() * sizeof(double));
    }

    void ShapeStateSpace::serialize(void *serialization, const State *state) const
    {
        std::memcpy(serialization, asShape(state)->values, getSerializationLength());
    }

    void ShapeStateSpace::deserialize(State *state, const void *serialization) const
    {
        std::memcpy(asShape(state)->values, serialization, getSerializationLength());
    }

    ompl::base::StateSamplerPtr ShapeStateSpace::allocDefaultStateSampler() const
    {
        return std::make_shared<ShapeStateSampler>(this);
    }

    State *ShapeStateSpace::allocState() const
    {
        auto *state = new StateType();
        state->values = new double[valueCount()]();
        return state;
    }

    void ShapeStateSpace::freeState(State *state) const
    {
        auto *shapeState = asShape(state);
        delete[] shapeState->values;
        delete shapeState;
    }

    double *ShapeStateSpace::getValueAddressAtIndex(State *state, unsigned int index) const
    {
        return index < valueCount() ? asShape(state)->values + index : nullptr;
    }

    void ShapeStateSpace::printState(const State *state, std::ostream &out) const
    {
        out << "ShapeState [";
        for (std::size_t i = 0; i < robot_.size(); ++i)
        {
            const SectionShape shape = asShape(state)->section(i);
            out << (i == 0 ? "" : " | ") << "s=" << shape.s << " kappa=" << shape.kappa << " phi=" << shape.phi;
        }
        out << "]" << std::endl;
    }

    void ShapeStateSpace::printSettings(std::ostream &out) const
    {
        out << "Shape state space '" << getName() << "' (" << (motion_ == MotionMode::PlanarYZ ? "planar YZ" : "spatial")
            << ") of dimension " << getDimension() << ", per section [l_min, l_max] x [0, kappa_bound] x SO(2), "
            << "bending weight:";
        for (const SectionData &section : sections_)
            out << " " << section.weight;
        out << std::endl;
        printProjections(out);
    }

    void ShapeStateSpace::registerProjections()
    {
        registerDefaultProjection(std::make_shared<TipProjection>(this));
    }

    const ShapeStateSpace &requireShapeStateSpace(const ompl::base::StateSpace &space, const std::string &user)
    {
        const auto *shapes = dynamic_cast<const ShapeStateSpace *>(&space);
        if (shapes == nullptr)
            throw InputError(user + ": the state space '" + space.getName() + "' is not a ShapeStateSpace");
        return *shapes;
    }
} // namespace crplan
