#include "crplan/core/detail/VectorMath.hpp"

#include <cmath>

#if defined(CRPLAN_HAVE_LIBMVEC) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>

// libmvec's entry points (x86-64 vector function ABI: 'b' SSE, 'd' AVX2; 'v', one vector
// argument, 'vv' two). The AVX2 one takes its arguments in ymm registers, so only code compiled for
// AVX2 may call it: the two versions of each function below, chosen at load time by the CPU
// (GCC/Clang function multi-versioning). Both take and return memory, which keeps their
// calling convention the same.
extern "C" __m128d _ZGVbN2vv_atan2(__m128d y, __m128d x);
extern "C" __m256d _ZGVdN4vv_atan2(__m256d y, __m256d x);
extern "C" __m128d _ZGVbN2v_sin(__m128d x);
extern "C" __m128d _ZGVbN2v_cos(__m128d x);
extern "C" __m256d _ZGVdN4v_sin(__m256d x);
extern "C" __m256d _ZGVdN4v_cos(__m256d x);

namespace crplan
{
    namespace
    {
        __attribute__((target("default"))) void atan2Lanes(const double *y, const double *x, double *out)
        {
            _mm_storeu_pd(out, _ZGVbN2vv_atan2(_mm_loadu_pd(y), _mm_loadu_pd(x)));
            _mm_storeu_pd(out + 2, _ZGVbN2vv_atan2(_mm_loadu_pd(y + 2), _mm_loadu_pd(x + 2)));
        }

        __attribute__((target("avx2"))) void atan2Lanes(const double *y, const double *x, double *out)
        {
            _mm256_storeu_pd(out, _ZGVdN4vv_atan2(_mm256_loadu_pd(y), _mm256_loadu_pd(x)));
        }

        __attribute__((target("default"))) void sinCosLanes(const double *x, double *sines, double *cosines)
        {
            for (int k = 0; k < 4; k += 2)
            {
                const __m128d v = _mm_loadu_pd(x + k);
                _mm_storeu_pd(sines + k, _ZGVbN2v_sin(v));
                _mm_storeu_pd(cosines + k, _ZGVbN2v_cos(v));
            }
        }

        __attribute__((target("avx2"))) void sinCosLanes(const double *x, double *sines, double *cosines)
        {
            const __m256d v = _mm256_loadu_pd(x);
            _mm256_storeu_pd(sines, _ZGVdN4v_sin(v));
            _mm256_storeu_pd(cosines, _ZGVdN4v_cos(v));
        }
    } // namespace

    // The calls that dispatch must see every version: here, not in the callers' files.
    void atan2x4(const double *y, const double *x, double *out)
    {
        atan2Lanes(y, x, out);
    }

    void sincos4(const double *x, double *sines, double *cosines)
    {
        sinCosLanes(x, sines, cosines);
    }
} // namespace crplan

#else

namespace crplan
{
    void atan2x4(const double *y, const double *x, double *out)
    {
        for (int k = 0; k < 4; ++k)
            out[k] = std::atan2(y[k], x[k]);
    }

    void sincos4(const double *x, double *sines, double *cosines)
    {
        for (int k = 0; k < 4; ++k)
        {
            sines[k] = std::sin(x[k]);
            cosines[k] = std::cos(x[k]);
        }
    }
} // namespace crplan

#endif
