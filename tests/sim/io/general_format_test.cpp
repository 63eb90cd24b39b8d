// FormatGeneral against the C library: truth is glibc's snprintf("%.*g"), an independent,
// correctly rounded implementation of the same specification (C17 7.21.6.1, the g conversion).
#include "sim/io/general_format.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace magsim {
namespace {

std::string Ours(double v, int digits) {
  char buf[kMaxGeneralChars + 8];
  char* end = FormatGeneral(buf, v, digits);
  EXPECT_LE(end - buf, kMaxGeneralChars) << v;
  return {buf, end};
}

std::string Libc(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// Compares every precision 1–17 for one value; returns the number of mismatches so that a
// failing sweep reports a count instead of a million lines.
int Mismatches(double v) {
  int bad = 0;
  for (int digits = 1; digits <= 17; ++digits) {
    const std::string ours = Ours(v, digits), libc = Libc(v, digits);
    if (ours != libc) {
      if (++bad <= 3) ADD_FAILURE() << "%." << digits << "g of " << Libc(v, 17) << ": ours " << ours << ", libc " << libc;
    }
  }
  return bad;
}

TEST(GeneralFormat, SpecialValuesAndStyleBoundaries) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double v : {0.0, -0.0, inf, -inf, std::nan(""), 1.0, -1.0, 0.5, 1.5, 2.5, 0.0001, 0.00001, 1e-5, 9.99995e-5,
                   123456789.0, 1e9, 999999999.5, 9.9999999995, 0.1, 0.3, 1.0 / 3.0, 5e-324, 2.2250738585072014e-308,
                   1.7976931348623157e308, 1e22, 1e23, 1e-22, 1e-23}) {
    EXPECT_EQ(Mismatches(v), 0) << v;
    EXPECT_EQ(Mismatches(-v), 0) << -v;
  }
  // Pinned examples of the style the logs use (9 digits).
  EXPECT_EQ(Ours(5.0, 9), "5");
  EXPECT_EQ(Ours(-3.0000000012, 9), "-3");
  EXPECT_EQ(Ours(21345.678912345, 9), "21345.6789");
  EXPECT_EQ(Ours(1.2345e-7, 9), "1.2345e-07");
  EXPECT_EQ(Ours(1e9, 9), "1e+09");
}

// A CSV line is the same numbers joined by commas, ended by a newline.
TEST(GeneralFormat, RowJoinsTheNumbers) {
  const std::vector<double> values = {0.0, -1.5, std::nan(""), 21345.678912345, -1.2345e-7, 1e300};
  std::string expected;
  for (double v : values) expected += Libc(v, 9) + ",";
  expected.back() = '\n';
  std::vector<char> buf(values.size() * (kMaxGeneralChars + 1) + 1);
  char* end = FormatGeneralRow(buf.data(), values, 9);
  EXPECT_EQ(std::string(buf.data(), end), expected);
  end = FormatGeneralRow(buf.data(), {}, 9);
  EXPECT_EQ(std::string(buf.data(), end), "\n");
}

// Neighbours of every power of ten, where the exponent estimate and the carry into the next
// power (9.99…95 → 10) are decided.
TEST(GeneralFormat, NeighboursOfPowersOfTen) {
  int bad = 0;
  for (int k = -40; k <= 40; ++k) {
    const double p = std::pow(10.0, k);
    double below = p, above = p;
    for (int i = 0; i < 4; ++i) {
      below = std::nextafter(below, 0.0);
      above = std::nextafter(above, 1e300);
      bad += Mismatches(below) + Mismatches(above);
    }
    bad += Mismatches(p);
    for (int digits = 1; digits <= 15; ++digits) {  // x.xxx5 · 10^k just below the next power
      bad += Mismatches(p * (10.0 - 5.0 * std::pow(10.0, -digits)));
    }
  }
  EXPECT_EQ(bad, 0);
}

// Exact binary ties (m + 1/2 at every scale that is exact in binary) must round half to even,
// as glibc does; the fast path has to recognise them and defer.
TEST(GeneralFormat, ExactTiesRoundHalfToEven) {
  int bad = 0;
  for (int m = 0; m < 2000; ++m) {
    for (int j = 0; j <= 6; ++j) bad += Mismatches((m + 0.5) * std::pow(10.0, j));
    bad += Mismatches((m + 0.5) / 1024.0);
  }
  EXPECT_EQ(bad, 0);
}

// 100 000 random doubles with random bit patterns over the whole range and 300 000 with
// magnitudes like the logs' (1e-12 … 1e6), both signs, every precision 1–17.
TEST(GeneralFormat, RandomValuesMatchTheCLibrary) {
  std::mt19937_64 rng(20261213);
  int bad = 0;
  for (int i = 0; i < 100000; ++i) {
    double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    bad += Mismatches(v);
  }
  std::uniform_real_distribution<double> log10_mag(-12.0, 6.0);
  for (int i = 0; i < 300000; ++i) {
    const double v = std::pow(10.0, log10_mag(rng)) * (rng() & 1 ? 1.0 : -1.0);
    bad += Mismatches(v);
  }
  EXPECT_EQ(bad, 0);
}

// 17 significant digits identify every double: the text reads back to the same bits.
TEST(GeneralFormat, SeventeenDigitsRoundTrip) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100000; ++i) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    const std::string text = Ours(v, 17);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(std::strtod(text.c_str(), nullptr)), std::bit_cast<std::uint64_t>(v))
        << text;
  }
}

}  // namespace
}  // namespace magsim
