#include "crplan/base/EndpointGoal.hpp"
#include "crplan/core/ConfigurationDistances.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/core/JonesLimits.hpp"

#include <ompl/base/SpaceInformation.h>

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

    void EndpointGoal::sampleGoal(ompl::base::State *state) const
    {
        const std::lock_guard<std::mutex> lock(rngMutex_);
        const Robot &robot = space_.robot();
        const std::size_t n = robot.size();
        const Eigen::Matrix3d base = robot.base().rotation();
        const double perSection = threshold_ / double(n);
        Points xyz(n);
        Shape shape(n);
        for (int attempt = 0; attempt < 64; ++attempt)
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                // A random offset in the ball (planar: disc in the base YZ plane) of radius perSection.
                Eigen::Vector3d u(rng_.gaussian01(), rng_.gaussian01(), rng_.gaussian01());
                if (space_.motionMode() == MotionMode::PlanarYZ)
                    u.x() = 0.0;
                const double radius = perSection * std::cbrt(rng_.uniform01());
                xyz[i] = endpoints_[i] + base * (radius * u.normalized());
            }
            if (inverseKinematics(robot, xyz.data(), shape.data(), nullptr, exact_.data()) != IkFailure::None ||
                !withinLimits(robot, shape.data()))
                continue;
            space_.fromShape(shape, state);
            if (si_->isValid(state))
                return;
        }
        space_.fromShape(exact_, state);
    }

    unsigned int EndpointGoal::maxSampleCount() const
    {
        // Finite: planners such as BIT* draw goal samples until this count is reached.
        return kGoalSamples;
    }
} // namespace crplan
