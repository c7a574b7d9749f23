#include "crplan/potential/LatticeKey.hpp"

#include <boost/container_hash/hash.hpp>

namespace crplan
{
    LatticeKey::LatticeKey(const std::vector<Eigen::Vector3i> &coordinates)
    {
        coordinates_.reserve(3 * coordinates.size());
        for (const Eigen::Vector3i &k : coordinates)
            coordinates_.insert(coordinates_.end(), {k.x(), k.y(), k.z()});
    }

    std::size_t LatticeKey::Hash::operator()(const LatticeKey &key) const
    {
        return boost::hash_range(key.coordinates_.begin(), key.coordinates_.end());
    }
} // namespace crplan
