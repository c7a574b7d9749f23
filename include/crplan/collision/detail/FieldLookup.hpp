#pragma once
// DistanceField::distanceAt, written once for `double` and for Lanes4 (four points side by side,
// as the prefix tree's lanes hold them): the same operations in every lane, so both give the same
// values to the bit. The field must not be empty.
#include "crplan/collision/DistanceField.hpp"
#include "crplan/core/detail/Lanes.hpp"

#include <cmath>
#include <cstdint>

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace crplan
{
    namespace detail::field_lookup
    {
        using Index4 = std::int64_t __attribute__((vector_size(4 * sizeof(std::int64_t))));

        /// The integer part of a non-negative index (truncation is the floor there).
        inline std::int64_t whole(double c) { return std::int64_t(c); }
        inline Index4 whole(const Lanes4 &c) { return __builtin_convertvector(c, Index4); }
        inline double real(std::int64_t i) { return double(i); }
        inline Lanes4 real(const Index4 &i) { return __builtin_convertvector(i, Lanes4); }

        inline double gather(const float *v, std::int64_t i) { return v[i]; }
        inline Lanes4 gather(const float *v, const Index4 &i) { return Lanes4{v[i[0]], v[i[1]], v[i[2]], v[i[3]]}; }

        inline double root(double x) { return std::sqrt(x); }
        inline Lanes4 root(const Lanes4 &x)
        {
            return Lanes4{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
        }
    } // namespace detail::field_lookup

    // Always inlined: a Lanes4 returned by a call would pass differently in the AVX2 clones of the
    // CRPLAN_HOT_LOOP callers than in this function's own (baseline) code.
    template <class T>
    __attribute__((always_inline)) inline T DistanceField::distanceAt(const T &px, const T &py, const T &pz) const
    {
        using namespace detail::field_lookup;
        using I = decltype(whole(px));
        const T zero{};
        // Continuous index (cell centres at integers), clamped to the grid's centres; the part
        // of p past the grid is added back as a distance.
        const T u[3] = {(px - origin_.x()) * inverse_ - 0.5, (py - origin_.y()) * inverse_ - 0.5,
                        (pz - origin_.z()) * inverse_ - 0.5};
        T t[3], outside = zero;
        I i[3];
        for (int r = 0; r < 3; ++r)
        {
            const T c = lanesMin(lanesMax(u[r], zero), zero + last_[r]);
            outside += (u[r] - c) * (u[r] - c);
            // The last cell's upper centre is the grid's last: index n − 2 with t = 1 there.
            const T cell = lanesMin(real(whole(c)), zero + (last_[r] - 1.0));
            i[r] = whole(cell);
            t[r] = c - cell;
        }
        const std::int64_t dy = n_.x(), dz = std::int64_t(n_.x()) * n_.y();
        const I o = (i[2] * n_.y() + i[1]) * n_.x() + i[0];
        const float *v = values_.data();
        const T v000 = gather(v, o), v100 = gather(v, o + 1), v010 = gather(v, o + dy), v110 = gather(v, o + dy + 1);
        const T v001 = gather(v, o + dz), v101 = gather(v, o + dz + 1), v011 = gather(v, o + dz + dy),
                v111 = gather(v, o + dz + dy + 1);
        const T x00 = v000 + t[0] * (v100 - v000), x10 = v010 + t[0] * (v110 - v010);
        const T x01 = v001 + t[0] * (v101 - v001), x11 = v011 + t[0] * (v111 - v011);
        const T y0 = x00 + t[1] * (x10 - x00), y1 = x01 + t[1] * (x11 - x01);
        return y0 + t[2] * (y1 - y0) + h_ * root(outside);
    }
} // namespace crplan

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
