// Seeded noise streams. Truth values: determinism (same (seed, name) ⇒ the same sequence, by
// construction of a pure function of the pair), distinctness of different seeds and names, and the
// first two moments of the Gaussian deviates against N(0, 1) within 4 standard errors.
#include <gtest/gtest.h>

#include <cmath>

#include "core/random_stream.hpp"

namespace magsim {
namespace {

TEST(sensors_random_stream, SameSeedAndNameGiveTheSameSequence) {
  RandomStream a(7, "magnetometer"), b(7, "magnetometer");
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.Gaussian(), b.Gaussian());
}

TEST(sensors_random_stream, DifferentSeedsOrNamesGiveDifferentSequences) {
  RandomStream a(7, "magnetometer"), b(8, "magnetometer"), c(7, "attitude");
  int equal_ab = 0, equal_ac = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.Gaussian();
    equal_ab += x == b.Gaussian();
    equal_ac += x == c.Gaussian();
  }
  EXPECT_EQ(equal_ab, 0);
  EXPECT_EQ(equal_ac, 0);
  EXPECT_NE(StreamSeed(0, "magnetometer"), StreamSeed(0, "attitude"));
  EXPECT_NE(StreamSeed(0, "magnetometer"), StreamSeed(1, "magnetometer"));
}

TEST(sensors_random_stream, GaussianHasUnitVarianceAndZeroMean) {
  RandomStream s(12345, "test");
  constexpr int kN = 100000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double x = s.Gaussian();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / kN, 0.0, 4.0 / std::sqrt(kN));
  EXPECT_NEAR(sum2 / kN, 1.0, 4.0 * std::sqrt(2.0 / kN));  // var of x² is 2 for N(0, 1)
}

TEST(sensors_random_stream, UniformIsInTheUnitInterval) {
  RandomStream s(3, "u");
  double sum = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const double u = s.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 10000, 0.5, 4.0 * std::sqrt(1.0 / 12.0 / 10000));
}

}  // namespace
}  // namespace magsim
