#include "core/sincos_block.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace magsim {
namespace {

constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
// π/2 = kHalfPiHi + kHalfPiMid + kHalfPiLo + O(1e-37); Hi and Mid keep 33 significant bits.
constexpr double kHalfPiHi = 0x1.921fb544p+0;
constexpr double kHalfPiMid = 0x1.0b4611a6p-34;
constexpr double kHalfPiLo = 0x1.3198a2e037073p-69;
// Adding 1.5·2^52 rounds a |v| < 2^51 to an integer and leaves it in the low mantissa bits.
constexpr double kRoundingShift = 0x1.8p52;
// The largest |x| reduced here: |k| ≤ 16, far inside the exact range of k·kHalfPiHi.
constexpr double kMaxReducedArgument = 16.0 * 1.5707963267948966;

// Taylor coefficients (−1)^j / (2j+1)! and (−1)^j / (2j)!, from j = 1 and j = 2.
constexpr double kSin[] = {-1.0 / 6.0,
                           1.0 / 120.0,
                           -1.0 / 5040.0,
                           1.0 / 362880.0,
                           -1.0 / 39916800.0,
                           1.0 / 6227020800.0,
                           -1.0 / 1307674368000.0,
                           1.0 / 355687428096000.0};
constexpr double kCos[] = {1.0 / 24.0,
                           -1.0 / 720.0,
                           1.0 / 40320.0,
                           -1.0 / 3628800.0,
                           1.0 / 479001600.0,
                           -1.0 / 87178291200.0,
                           1.0 / 20922789888000.0,
                           -1.0 / 6402373705728000.0};

}  // namespace

// Two versions chosen at load time by the CPU: AVX2 doubles the lanes of the loop below. AVX2 alone,
// not FMA, so that no multiply-add is fused and both versions round every operation alike: the
// same bits (sincos_block_test runs whichever the machine picks; frames and field tests compare).
__attribute__((target_clones("avx2", "default")))
void SinCosBlock(std::size_t count, const double* x_rad, double* sin_x, double* cos_x) {
  for (std::size_t i = 0; i < count; ++i) {
    const double x = x_rad[i];
    const double shifted = x * kTwoOverPi + kRoundingShift;
    const double k = shifted - kRoundingShift;
    const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted) & 3u;  // k mod 4, k < 0 too
    // r + r_tail = x − k·π/2: x − k·Hi is exact (Sterbenz), k·Mid exact; the two roundings after it
    // are recovered exactly (Fast2Sum, the first operand the larger) and carried as r_tail.
    const double a = x - k * kHalfPiHi, b = k * kHalfPiMid, c = k * kHalfPiLo;
    const double t = a - b;
    const double r = t - c;
    const double r_tail = ((a - t) - b) + ((t - r) - c);
    const double z = r * r;
    double ps = kSin[7];
    for (int j = 6; j >= 0; --j) ps = ps * z + kSin[j];
    double pc = kCos[7];
    for (int j = 6; j >= 0; --j) pc = pc * z + kCos[j];
    // sin(r + ε) = sin r + ε·cos r and cos(r + ε) = cos r − ε·sin r to first order in ε ~ 1e-17.
    // In cos, 1 − z/2 is split into w and the exact rounding error of w, added back with the rest.
    const double half_z = 0.5 * z;
    const double sin_r = r + (r * z * ps + r_tail * (1.0 - half_z));
    const double w = 1.0 - half_z;
    const double cos_r = w + ((((1.0 - w) - half_z) + z * z * pc) - r * r_tail);
    // Odd quadrants swap sin and cos; sin is negative in quadrants 2 and 3, cos in 1 and 2. Done on
    // the bits so that the loop has no branch.
    const std::uint64_t swap = 0u - (quadrant & 1u);
    const std::uint64_t sin_r_bits = std::bit_cast<std::uint64_t>(sin_r), cos_r_bits = std::bit_cast<std::uint64_t>(cos_r);
    const std::uint64_t sin_bits = ((sin_r_bits & ~swap) | (cos_r_bits & swap)) ^ ((quadrant & 2u) << 62);
    const std::uint64_t cos_bits = ((cos_r_bits & ~swap) | (sin_r_bits & swap)) ^ (((quadrant + 1u) & 2u) << 62);
    // sin(−0) = −0: the exact zero tail above would turn r = −0 into +0.
    sin_x[i] = x == 0.0 ? x : std::bit_cast<double>(sin_bits);
    cos_x[i] = std::bit_cast<double>(cos_bits);
  }
  // A second pass for the rare far angles: a count kept in the loop above stops GCC vectorising it.
  for (std::size_t i = 0; i < count; ++i) {
    if (std::fabs(x_rad[i]) <= kMaxReducedArgument) continue;  // false for a NaN
    sin_x[i] = std::sin(x_rad[i]);
    cos_x[i] = std::cos(x_rad[i]);
  }
}

}  // namespace magsim
