// SampleClock of sensors/sample_clock.hpp. Truth values: the sample times k·period written out, for
// caller steps that divide the period, that do not, and that are longer than it.
#include <gtest/gtest.h>

#include <vector>

#include "sensors/sample_clock.hpp"

namespace magsim {
namespace {

std::vector<int> DueSteps(double period_s, double step_s, int steps) {
  SampleClock clock(period_s);
  std::vector<int> due;
  double t = 0.0;
  for (int k = 0; k < steps; ++k) {
    if (clock.Due(t)) due.push_back(k);
    t += step_s;  // accumulated like a step loop's clock, with its round-off
  }
  return due;
}

TEST(sensors_sample_clock, SamplesEveryThirdStepDespiteAccumulatedRoundOff) {
  // 0.1 added three times is 0.30000000000000004 and ten times 0.9999999999999999: the tolerance
  // must still see t = 0.3, 0.6, 0.9, 1.2 as due.
  EXPECT_EQ(DueSteps(0.3, 0.1, 13), (std::vector<int>{0, 3, 6, 9, 12}));
}

TEST(sensors_sample_clock, PeriodNotAMultipleOfTheStepSamplesAtTheFirstStepAfter) {
  // Period 0.25 s, step 0.1 s: samples due at 0, 0.25, 0.5, 0.75, 1.0 → steps at 0, 0.3, 0.5, 0.8, 1.0.
  EXPECT_EQ(DueSteps(0.25, 0.1, 11), (std::vector<int>{0, 3, 5, 8, 10}));
}

TEST(sensors_sample_clock, StepLongerThanThePeriodSamplesOncePerCall) {
  // Period 0.1 s, step 0.25 s: every call is due once (the samples in between are skipped), and the
  // next due time is the first multiple of the period after the call.
  SampleClock clock(0.1);
  EXPECT_TRUE(clock.Due(0.0));
  EXPECT_TRUE(clock.Due(0.25));
  EXPECT_NEAR(clock.next_sample_s(), 0.3, 1e-15);
  EXPECT_FALSE(clock.Due(0.29));
  EXPECT_TRUE(clock.Due(0.3));
  EXPECT_FALSE(clock.Due(0.3));  // once per sample time
}

}  // namespace
}  // namespace magsim
