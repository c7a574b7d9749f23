#include "crplan/base/EndpointGoal.hpp"
#include "crplan/core/ConfigurationDistances.hpp"

#include "crplan/core/Error.hpp"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

namespace crplan
{
    EndpointGoal::EndpointGoal(const ompl::base::SpaceInformationPtr &si, Points endpoints, double tolerance)
        : ompl::base::GoalSampleableRegion(si)
        , space_(requireShapeStateSpace(*si->getStateSpace(), "end-point goal"))
        , endpoints_(std::move(endpoints))
        , exact_(inverseKinematics(space_.robot(), endpoints_))
    {
        if (!(tolerance > 0.0) || !std::isfinite(tolerance))
            throw InputError("goal tolerance must be a finite number > 0 (got " + std::to_string(tolerance) + ")");
        setThreshold(tolerance);
    }

    double EndpointGoal::distanceGoal(const ompl::base::State *state) const
    {
        thread_local Shape shape;
        thread_local Points xyz;
        const Robot &robot = space_.robot();
        shape.resize(robot.size());
        xyz.resize(robot.size());
        space_.toShape(state, shape.data());
        forwardKinematics(robot, shape.data(), xyz.data());
        return endpointDistanceSum(xyz.data(), endpoints_.data(), xyz.size());
    }

    bool EndpointGoal::toGoalState(const Shape &shape, ompl::base::State *state) const
    {
        space_.fromShape(shape, state);
        // IK gives φ by atan2: planar shapes come out a rounding error off ±π/2, and φ = π occurs.
        space_.enforceBounds(state);
        return space_.satisfiesBounds(state) && isSatisfied(state) && si_->isValid(state);
    }

    bool EndpointGoal::drawGoalState(ompl::base::State *state) const
    {
        const Robot &robot = space_.robot();
        const std::size_t n = robot.size();
        const Eigen::Matrix3d base = robot.base().rotation();
        const double perSection = threshold_ / double(n);
        Points xyz(n);
        const std::lock_guard<std::mutex> lock(rngMutex_);
        for (std::size_t i = 0; i < n; ++i)
        {
            // A random offset in the ball (planar: disc in the base YZ plane) of radius perSection.
            Eigen::Vector3d u(rng_.gaussian01(), rng_.gaussian01(), rng_.gaussian01());
            if (space_.motionMode() == MotionMode::PlanarYZ)
                u.x() = 0.0;
            const double radius = perSection * std::cbrt(rng_.uniform01());
            xyz[i] = endpoints_[i] + base * (radius * u.normalized());
        }
        Shape shape(n);
        return inverseKinematics(robot, xyz.data(), shape.data(), nullptr, exact_.data()) == IkFailure::None &&
               toGoalState(shape, state);
    }

    const std::optional<Shape> &EndpointGoal::reference() const
    {
        std::call_once(searched_,
                       [this]
                       {
                           ompl::base::ScopedState<> state(si_);
                           bool found = toGoalState(exact_, state.get());
                           for (int draw = 0; draw < kReferenceDraws && !found; ++draw)
                               found = drawGoalState(state.get());
                           if (found)
                               reference_ = space_.toShape(state.get());
                       });
        return reference_;
    }

    void EndpointGoal::sampleGoal(ompl::base::State *state) const
    {
        for (int draw = 0; draw < kDrawsPerSample; ++draw)
            if (drawGoalState(state))
                return;
        space_.fromShape(reference().value_or(exact_), state);
    }

    unsigned int EndpointGoal::maxSampleCount() const
    {
        return reference() ? kGoalSamples : 0;
    }
} // namespace crplan
