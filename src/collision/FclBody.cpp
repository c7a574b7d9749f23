#include "crplan/collision/detail/FclBody.hpp"

namespace crplan
{
    detail::FclBody::FclBody(const detail::CapsuleChain &body)
    {
        for (std::size_t k = 0; k < body.size(); ++k)
        {
            shapes_.push_back(std::make_shared<fcl::Capsuled>(body.radius(k), 0.0));
            objects_.push_back(std::make_unique<fcl::CollisionObjectd>(shapes_.back()));
        }
    }

    void detail::FclBody::sync(const detail::CapsuleChain &body)
    {
        if (current_)
            return;
        for (std::size_t k = 0; k < size(); ++k)
        {
            // fcl::Capsule lies along its local z, centred: place it on the segment's midpoint.
            const Eigen::Vector3d axis = body.end(k) - body.start(k);
            const double length = axis.norm();
            fcl::Transform3d pose = fcl::Transform3d::Identity();
            pose.translation() = 0.5 * (body.start(k) + body.end(k));
            if (length > 0.0)
                pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
            shapes_[k]->radius = body.radius(k); // per configuration: the arc chords' sagitta
            shapes_[k]->lz = length;
            shapes_[k]->computeLocalAABB();
            objects_[k]->setTransform(pose);
            objects_[k]->computeAABB();
        }
        current_ = true;
    }
} // namespace crplan
