#include "crplan/potential/EndpointLattice.hpp"

#include "crplan/core/Error.hpp"

#include <cmath>
#include <limits>

namespace crplan
{
    Neighbourhood parseNeighbourhood(const std::string &name)
    {
        if (name == "full")
            return Neighbourhood::Full;
        if (name == "planar_yz")
            return Neighbourhood::PlanarYZ;
        if (name == "axis")
            return Neighbourhood::Axis;
        throw InputError("neighbourhood '" + name + "': expected full, planar_yz or axis");
    }

    const char *toString(Neighbourhood neighbourhood)
    {
        switch (neighbourhood)
        {
        case Neighbourhood::Full:
            return "full";
        case Neighbourhood::PlanarYZ:
            return "planar_yz";
        case Neighbourhood::Axis:
            return "axis";
        }
        return "unknown";
    }

    EndpointLattice::EndpointLattice(std::size_t sections, double step, Neighbourhood neighbourhood,
                                     const Eigen::Matrix3d &baseRotation)
        : sections_(sections)
        , step_(step)
        , neighbourhood_(neighbourhood)
        , axes_(baseRotation)
        , coordinates_(neighbourhood == Neighbourhood::PlanarYZ ? 2 : 3)
    {
        if (!std::isfinite(step) || step <= 0.0)
            throw InputError("lattice step must be a finite number > 0 (got " + std::to_string(step) + ")");
        if (neighbourhood == Neighbourhood::Axis)
        {
            size_ = 1 + 6 * sections;
            current_ = 0;
            return;
        }
        digitBase_ = coordinates_ == 3 ? 27 : 9;
        const double total = std::pow(double(digitBase_), double(sections));
        if (total > double(std::numeric_limits<unsigned>::max()))
            throw InputError("lattice neighbourhood of " + std::to_string(sections) + " sections is too large (" +
                             std::to_string(total) + " candidates); use the axis neighbourhood");
        size_ = std::size_t(total);
        const std::size_t zeroDigit = coordinates_ == 3 ? 13 : 4; // every coordinate at its middle offset
        for (std::size_t i = 0, place = 1; i < sections; ++i, place *= digitBase_)
            current_ += zeroDigit * place;
    }

    Eigen::Vector3i EndpointLattice::offset(std::size_t c, std::size_t section) const
    {
        Eigen::Vector3i o = Eigen::Vector3i::Zero();
        if (neighbourhood_ == Neighbourhood::Axis)
        {
            if (c == 0 || (c - 1) / 6 != section)
                return o;
            const std::size_t k = (c - 1) % 6;
            o[int(k / 2)] = k % 2 == 0 ? -1 : 1;
            return o;
        }
        std::size_t digit = c;
        for (std::size_t i = 0; i < section; ++i)
            digit /= digitBase_;
        digit %= digitBase_;
        const int first = coordinates_ == 3 ? 0 : 1; // planar moves y then z
        for (unsigned j = 0; j < coordinates_; ++j, digit /= 3)
            o[first + int(j)] = int(digit % 3) - 1;
        return o;
    }

} // namespace crplan
