#pragma once
// FCL capsules mirroring a CapsuleChain. FCL collision objects carry their pose and are mutated
// to follow the body, so each query thread owns one FclBody (see CollisionWorld's object pool).
#include "crplan/collision/detail/CapsuleChain.hpp"

#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <vector>

namespace crplan::detail
{
    class FclBody
    {
    public:
        explicit FclBody(const CapsuleChain &body);

        /// The capsules no longer match the body (call after CapsuleChain::update).
        void invalidate() { current_ = false; }

        /// Poses and sizes every capsule as `body`'s unless already done since the last invalidate().
        void sync(const CapsuleChain &body);

        std::size_t size() const { return objects_.size(); }
        fcl::CollisionObjectd &capsule(std::size_t k) { return *objects_[k]; }

    private:
        std::vector<std::shared_ptr<fcl::Capsuled>> shapes_;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
        bool current_{false};
    };
} // namespace crplan::detail
