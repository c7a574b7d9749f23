#pragma once
// OMPL state validity for the arm: a ShapeStateSpace state is valid when every section is within
// its Jones limits (docs/jones-limits.md) and the body's clearance exceeds the world's safety margin
// (docs/kinematics.md §3, docs/potentials.md §4).
#include "crplan/collision/CollisionWorld.hpp"
#include "crplan/base/ShapeStateSpace.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <memory>
#include <string>

namespace crplan
{
    /// Thread-safe (every method is const and keeps no per-call state in the object).
    class ArmValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /// `si` must be over a ShapeStateSpace whose robot has the world's sections (same
        /// parameters and base pose); throws InputError otherwise.
        ArmValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const CollisionWorld> world);

        bool isValid(const ompl::base::State *state) const override;
        /// `dist` = clearance(state); valid ⇔ dist > the world's safety margin.
        bool isValid(const ompl::base::State *state, double &dist) const override;
        /// The body's clearance (CollisionWorld::clearance: exact, +inf with nothing to meet); 0 for
        /// a state outside the Jones limits.
        double clearance(const ompl::base::State *state) const override;
        /// clearance(state) − the world's safety margin within the Jones limits, −inf outside them:
        /// > 0 ⇔ valid. Exact where below `enough`, any value ≥ `enough` otherwise (the motion
        /// validator's certificates, docs/motion-model.md §4, need no more).
        virtual double marginExcess(const ompl::base::State *state, double enough) const;

        const CollisionWorld &world() const { return *world_; }

    private:
        /// The state's shape when it is within the limits, else empty.
        Shape limitValidShape(const ompl::base::State *state) const;

        const ShapeStateSpace &space_;
        std::shared_ptr<const CollisionWorld> world_;
    };

    /// `si`'s state validity checker as an ArmValidityChecker; throws InputError naming `user` when
    /// none is set or it is another checker (as the potential planners need, docs/planners.md §5).
    const ArmValidityChecker &requireArmValidityChecker(const ompl::base::SpaceInformation &si,
                                                        const std::string &user);
} // namespace crplan
