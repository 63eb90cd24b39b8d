// Log number formatting: a value read back from its text must be within half a unit of the 9th
// significant digit (truth: the decimal definition of 9-digit rounding), integers exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "sim/number_format.hpp"

namespace magsim {
namespace {

std::string Text(double v) {
  std::string s;
  AppendNumber9(s, v);
  return s;
}

TEST(NumberFormat, IntegersAndSpecialValuesAreExact) {
  EXPECT_EQ(Text(0.0), "0");
  EXPECT_EQ(Text(-0.0), "0");
  EXPECT_EQ(Text(12000.0), "12000");
  EXPECT_EQ(Text(-3.0), "-3");
  EXPECT_EQ(Text(1.5), "1.5e+00");
  EXPECT_EQ(Text(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(Text(std::nan("")), "nan");
  EXPECT_EQ(Text(-INFINITY), "-inf");
}

TEST(NumberFormat, NineSignificantDigitsRoundTrip) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 100000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    if (v == std::floor(v)) continue;
    const double back = std::stod(Text(v));
    // Half a unit in the 9th digit is 5e-9 relative; 1e-15 more covers the binary conversions.
    EXPECT_LE(std::fabs(back - v), (5e-9 + 1e-15) * std::fabs(v)) << Text(v) << " for " << v;
  }
}

TEST(NumberFormat, RoundingCarriesIntoTheExponent) {
  EXPECT_EQ(Text(9.9999999996e-3), "1e-02");
  EXPECT_EQ(Text(0.999999999951), "1e+00");
  EXPECT_EQ(Text(1.23456789e100), "1.23456789e+100");
}

}  // namespace
}  // namespace magsim
