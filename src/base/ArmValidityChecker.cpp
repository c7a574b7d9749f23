#include "crplan/base/ArmValidityChecker.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/core/JonesLimits.hpp"

#include <boost/core/demangle.hpp>

#include <typeinfo>

namespace crplan
{
    namespace
    {
        bool sameSections(const Robot &a, const Robot &b)
        {
            if (a.size() != b.size())
                return false;
            for (std::size_t i = 0; i < a.size(); ++i)
            {
                const SectionParams &p = a.section(i), &q = b.section(i);
                if (p.lMin != q.lMin || p.lMax != q.lMax || p.d != q.d || p.deadLength != q.deadLength ||
                    p.radius != q.radius)
                    return false;
            }
            return true;
        }
    } // namespace

    ArmValidityChecker::ArmValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                           std::shared_ptr<const CollisionWorld> world)
        : ompl::base::StateValidityChecker(si)
        , space_(requireShapeStateSpace(*si->getStateSpace(), "arm validity checker"))
        , world_(std::move(world))
    {
        if (!world_)
            throw InputError("arm validity checker: no collision world given");
        if (!sameSections(world_->robot(), space_.robot()))
            throw InputError("arm validity checker: the collision world's robot '" + world_->robot().name() +
                             "' and the state space's '" + space_.robot().name() + "' have different sections");
        // The planners take forward kinematics from the space and clearances from the world: one base.
        if (world_->robot().base().matrix() != space_.robot().base().matrix())
            throw InputError("arm validity checker: the collision world's robot '" + world_->robot().name() +
                             "' and the state space's '" + space_.robot().name() + "' stand on different base poses");
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    Shape ArmValidityChecker::limitValidShape(const ompl::base::State *state) const
    {
        Shape shape = space_.toShape(state);
        if (!withinLimits(space_.robot(), shape.data()))
            shape.clear();
        return shape;
    }

    bool ArmValidityChecker::isValid(const ompl::base::State *state) const
    {
        const Shape shape = limitValidShape(state);
        return !shape.empty() && !world_->inCollision(shape.data());
    }

    bool ArmValidityChecker::isValid(const ompl::base::State *state, double &dist) const
    {
        dist = clearance(state);
        return dist > world_->safetyMargin(); // 0 outside the limits: never above a margin ≥ 0
    }

    double ArmValidityChecker::clearance(const ompl::base::State *state) const
    {
        const Shape shape = limitValidShape(state);
        return shape.empty() ? 0.0 : world_->clearance(shape.data());
    }

    double ArmValidityChecker::marginExcess(const ompl::base::State *state, double enough) const
    {
        return world_->marginExcess(space_.toShape(state).data(), enough);
    }

    const ArmValidityChecker &requireArmValidityChecker(const ompl::base::SpaceInformation &si,
                                                        const std::string &user)
    {
        const ompl::base::StateValidityChecker *checker = si.getStateValidityChecker().get();
        if (checker == nullptr)
            throw InputError(user + ": no state validity checker is set; a crplan::ArmValidityChecker is needed");
        const auto *arm = dynamic_cast<const ArmValidityChecker *>(checker);
        if (arm == nullptr)
            throw InputError(user + ": the state validity checker (" + boost::core::demangle(typeid(*checker).name()) +
                             ") is not a crplan::ArmValidityChecker");
        return *arm;
    }
} // namespace crplan
