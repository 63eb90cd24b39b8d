#pragma once

#include <cstddef>

namespace magsim {

/// sin_x[i] = sin(x_rad[i]), cos_x[i] = cos(x_rad[i]) for i < count: the angles of a block of field
/// points (latitudes, longitudes), in one loop the compiler vectorises, where the library's scalar
/// sin/cos cost a tenth of a field evaluation each.
///
/// Method: x = k·π/2 + r with k the nearest integer to x·2/π and |r| ≲ π/4 (π/2 in three parts, the
/// first two with 33 significant bits, so k·part is exact for |k| < 2^20 and the reduction is good to
/// ~1e-35 rad for the |x| this path takes); sin r and cos r from their Taylor series to r^17 and r^18
/// (coefficients 1/n!; the first term left out is below 1e-19 relative on |r| ≤ π/4); the quadrant
/// k mod 4 swaps and negates them. Accuracy: within 1 ulp of the exact value (the test measures it
/// against long double at 10^6 angles); not the library's bits, which are within ½ ulp.
///
/// |x| > 16·π/2 (~1440°), an infinity or a NaN goes to std::sin / std::cos, so any input gives what
/// the library gives there (NaN for ±inf and NaN).
void SinCosBlock(std::size_t count, const double* x_rad, double* sin_x, double* cos_x);

}  // namespace magsim
