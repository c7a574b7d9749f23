#pragma once
// A configuration's integer lattice coordinates (docs/planners.md: 3 per section, in steps of δ from the
// leg's start) as one value that can be compared, ordered and hashed, so that visited sets on the
// end-point lattice recognise a revisit exactly.
#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace crplan
{
    class LatticeKey
    {
    public:
        explicit LatticeKey(const std::vector<Eigen::Vector3i> &coordinates);

        bool operator==(const LatticeKey &other) const { return coordinates_ == other.coordinates_; }
        bool operator<(const LatticeKey &other) const { return coordinates_ < other.coordinates_; }

        struct Hash
        {
            std::size_t operator()(const LatticeKey &key) const;
        };

    private:
        std::vector<int> coordinates_; ///< x, y, z of section 1, then of section 2, …
    };
} // namespace crplan
