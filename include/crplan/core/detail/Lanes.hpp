#pragma once
// Four doubles operated on side by side (the GCC/Clang vector extension): how the loops over a
// SampleBatch's lanes are written. In a CRPLAN_HOT_LOOP function's AVX2 version a Lanes4 is one
// register, otherwise two SSE2 registers. Each lane gets the scalar IEEE operations, so code
// written once for `double` and for Lanes4 gives the same results to the bit.
#include <cstring>

// These helpers are inline and never cross a library boundary, so GCC's note that passing a
// 32-byte vector differs with and without AVX (-Wpsabi) does not apply to them.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace crplan
{
    using Lanes4 = double __attribute__((vector_size(4 * sizeof(double))));
    constexpr unsigned kLanes4 = 4;

    inline Lanes4 loadLanes(const double *p)
    {
        Lanes4 v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }

    inline void storeLanes(double *p, const Lanes4 &v)
    {
        std::memcpy(p, &v, sizeof v);
    }

    /// std::min and std::max, lane by lane for Lanes4 (same result for the same operands).
    template <class T>
    inline T lanesMin(const T &a, const T &b)
    {
        return b < a ? b : a;
    }
    template <class T>
    inline T lanesMax(const T &a, const T &b)
    {
        return a < b ? b : a;
    }
} // namespace crplan

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
