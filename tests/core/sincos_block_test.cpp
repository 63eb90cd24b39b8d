// The vectorised sine and cosine of core/sincos_block.hpp. Truth: the C library's long double sinl
// and cosl (64-bit significand, ~2^-64 relative: an independent evaluation 2000 times finer than a
// double's ulp); the library's double sin and cos for the far arguments the kernel hands over to it.
#include "core/sincos_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/constants.hpp"

namespace magsim {
namespace {

// |value − truth| in units of the double ulp at the truth.
double UlpError(double value, long double truth) {
  const double t = static_cast<double>(truth);
  const double ulp = std::nextafter(std::fabs(t), std::numeric_limits<double>::infinity()) - std::fabs(t);
  return static_cast<double>(std::fabs(static_cast<long double>(value) - truth) / ulp);
}

struct Errors {
  double sin_ulp = 0.0, cos_ulp = 0.0;
};

Errors MaxErrors(const std::vector<double>& x) {
  std::vector<double> s(x.size()), c(x.size());
  SinCosBlock(x.size(), x.data(), s.data(), c.data());
  Errors e;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const long double xl = x[i];
    e.sin_ulp = std::max(e.sin_ulp, UlpError(s[i], sinl(xl)));
    e.cos_ulp = std::max(e.cos_ulp, UlpError(c[i], cosl(xl)));
  }
  return e;
}

TEST(core_sincos_block, RandomAnglesOverTheReducedRangeAreWithinOneUlp) {
  // |x| ≤ 25.2 rad: every quadrant count k from −16 to 16 the kernel reduces itself. Measured
  // maximum when written: 0.77 ulp for both; the bound is the header's promise.
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> angle(-25.2, 25.2), small(-1e-3, 1e-3);
  std::vector<double> x(1'000'000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = i % 10 == 0 ? small(rng) : angle(rng);
  const Errors e = MaxErrors(x);
  EXPECT_LE(e.sin_ulp, 1.0);
  EXPECT_LE(e.cos_ulp, 1.0);
}

TEST(core_sincos_block, DegreeAnglesAndMultiplesOfQuarterPiAreWithinOneUlp) {
  // The inputs of the field's point blocks: whole and half degrees to ±1440°, converted as the
  // block converts them, and the doubles nearest k·π/4, where the result of cos or sin is tiny
  // (cos(double(π/2)) = 6.12e-17) and only a reduction carried past one double keeps its digits.
  std::vector<double> x;
  for (int half_degrees = -2880; half_degrees <= 2880; ++half_degrees) x.push_back(0.5 * half_degrees * kDegToRad);
  for (int k = -32; k <= 32; ++k) x.push_back(k * (std::numbers::pi / 4.0));
  const Errors e = MaxErrors(x);
  EXPECT_LE(e.sin_ulp, 1.0);
  EXPECT_LE(e.cos_ulp, 1.0);
}

TEST(core_sincos_block, ExactValuesSignsAndFarArguments) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> x = {0.0, -0.0, 1e-300, -1e-300, 1e5, -1e300, inf, -inf, nan, 25.1, -25.1};
  std::vector<double> s(x.size()), c(x.size());
  SinCosBlock(x.size(), x.data(), s.data(), c.data());
  // sin(±0) = ±0 with its sign, cos(0) = 1, and sin x = x for a tiny x (exact in double).
  EXPECT_EQ(s[0], 0.0);
  EXPECT_FALSE(std::signbit(s[0]));
  EXPECT_TRUE(std::signbit(s[1]));
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(c[1], 1.0);
  EXPECT_EQ(s[2], 1e-300);
  EXPECT_EQ(s[3], -1e-300);
  EXPECT_EQ(c[2], 1.0);
  // Beyond 16·π/2, and for ±inf and NaN, the library's own values.
  for (std::size_t i = 4; i <= 8; ++i) {
    if (std::isnan(std::sin(x[i]))) {
      EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i])) << x[i];
    } else {
      EXPECT_EQ(s[i], std::sin(x[i])) << x[i];
      EXPECT_EQ(c[i], std::cos(x[i])) << x[i];
    }
  }
  // Odd and even: the kernel's k for −x is −k, so sin(−x) = −sin x and cos(−x) = cos x bit for bit.
  EXPECT_EQ(s[10], -s[9]);
  EXPECT_EQ(c[10], c[9]);
}

}  // namespace
}  // namespace magsim
