#pragma once
// Elementary functions four at a time from glibc's vector math library (libmvec), whose atan2
// runs at about ten times the throughput of the scalar one (benchmarks/README.md); the scalar
// functions where libmvec is not available. Each lane's
// result depends on that lane's arguments only, so callers may fill unused lanes with anything
// finite. Accuracy is libmvec's (within 4 ulp), not the scalar function's.

namespace crplan
{
    /// out[k] = atan2(y[k], x[k]) for k = 0…3.
    void atan2x4(const double *y, const double *x, double *out);
    /// sines[k] = sin(x[k]) and cosines[k] = cos(x[k]) for k = 0…3.
    void sincos4(const double *x, double *sines, double *cosines);
} // namespace crplan
