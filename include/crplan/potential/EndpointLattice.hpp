#pragma once
// The end-point lattice the potential planners walk (docs/planners.md): from the current Q^XYZ, every
// candidate whose coordinates each change by −δ, 0 or +δ.
#include "crplan/core/Kinematics.hpp"

#include <Eigen/Geometry>
#include <string>

namespace crplan
{
    enum class Neighbourhood
    {
        Full,     ///< 3n-neighbourhood: x, y, z of every section, 27^n candidates
        PlanarYZ, ///< y and z of every section (x fixed), 9^n candidates
        Axis      ///< ±δ on one coordinate at a time, 6n candidates plus the current one
    };

    Neighbourhood parseNeighbourhood(const std::string &name); ///< "full" | "planar_yz" | "axis"
    const char *toString(Neighbourhood neighbourhood);

    class EndpointLattice
    {
    public:
        /// Offsets are along the robot base frame's axes (the world's for an identity base).
        EndpointLattice(std::size_t sections, double step, Neighbourhood neighbourhood,
                        const Eigen::Matrix3d &baseRotation = Eigen::Matrix3d::Identity());

        std::size_t size() const { return size_; }
        double step() const { return step_; }
        /// The offsets' directions (columns): the robot base frame's axes.
        const Eigen::Matrix3d &axes() const { return axes_; }
        Neighbourhood neighbourhood() const { return neighbourhood_; }

        /// Full and planar neighbourhoods are products of per-section variants: candidate
        /// c = Σ_i d_i·V^i with section i's digit d_i < V = variantsPerSection() (27 or 9), and
        /// offset(c, i) depends on d_i only. 0 for the axis neighbourhood, which is not a product.
        std::size_t variantsPerSection() const { return digitBase_; }

        /// Index of the all-zero-offset candidate (the current configuration).
        std::size_t currentIndex() const { return current_; }

        /// Offset of candidate `c` for `section`, in lattice steps per coordinate (each −1, 0 or 1),
        /// in the thesis' order (docs/planners.md): a base-3^c counter per section, section 1 the fastest
        /// digit; within a section the first coordinate varies fastest over {−δ, 0, +δ}. Axis: the
        /// current one first, then per section and coordinate −δ, +δ.
        Eigen::Vector3i offset(std::size_t c, std::size_t section) const;

        /// The world point at integer lattice coordinates `k` from `origin`. Walking on integer
        /// coordinates keeps revisits exact whatever δ is.
        Eigen::Vector3d point(const Eigen::Vector3d &origin, const Eigen::Vector3i &k) const
        {
            return origin + step_ * (axes_ * k.cast<double>());
        }

    private:
        std::size_t sections_;
        double step_;
        Neighbourhood neighbourhood_;
        Eigen::Matrix3d axes_;
        unsigned coordinates_;     ///< coordinates moved per section: 3 (full) or 2 (planar)
        std::size_t digitBase_{0}; ///< 3^coordinates_
        std::size_t size_{0};
        std::size_t current_{0};
    };
} // namespace crplan
