// The interpolated Sun against the ephemeris it interpolates (truth: LowPrecisionSunPosition called
// directly at the same instant, itself tested against Vallado and erfa in sun_test.cpp) and the
// bounds its header derives: direction third order (Keplerian cancellation; asserted < 1e-12 rad),
// distance Δ²/8 · |d̈|/d ≤ 3.14e-11 relative; over a year every 7.3 s, and over a day at the loops'
// 0.5 s steps. Exact at the knots; the same bits whatever the calls before (the knots depend on the
// epoch and t only).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/time.hpp"
#include "environment/sun.hpp"
#include "environment/sun_track.hpp"

namespace magsim {
namespace {

double AngleRad(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

struct Worst {
  double angle_rad{0.0}, distance_relative{0.0};
};

Worst Compare(UtcTime epoch, double duration_s, double step_s) {
  InterpolatedSun sun(epoch);
  Worst w;
  for (double t = 0.0; t <= duration_s; t += step_s) {
    const SunPosition got = sun.At(t), expected = LowPrecisionSunPosition(epoch.PlusSeconds(t));
    w.angle_rad = std::max(w.angle_rad, AngleRad(got.r_Sun_I_m, expected.r_Sun_I_m));
    w.distance_relative = std::max(w.distance_relative, std::fabs(got.distance_au / expected.distance_au - 1.0));
  }
  return w;
}

TEST(environment_sun_track, StaysWithinTheDerivedBoundOfTheEphemerisOverAYearAndADay) {
  const double kDirectionBound_rad = 1e-12;  // third order: (n Δ)³ = 1.7e-12 with n Δ = 1.2e-4 rad
  const double kDistanceBound = 3.14e-11;    // Δ²/8 · n² (0.016708617 + 4 · 0.000139589) / 0.983292, the header's
  const Worst year = Compare(UtcFromCalendar(2016, 1, 1), 366.0 * 86400.0, 7.3);
  const Worst day = Compare(UtcFromCalendar(2024, 7, 4, 5, 6, 7.5), 86400.0, 0.5);  // near aphelion, off the hour
  std::printf("interpolated Sun: year max %.3g rad, %.3g relative; day max %.3g rad, %.3g relative\n",
              year.angle_rad, year.distance_relative, day.angle_rad, day.distance_relative);
  EXPECT_LT(year.angle_rad, kDirectionBound_rad);
  EXPECT_LT(year.distance_relative, kDistanceBound);
  EXPECT_LT(day.angle_rad, kDirectionBound_rad);
  EXPECT_LT(day.distance_relative, kDistanceBound);
  // Not vacuous: between the knots it is not the ephemeris itself.
  EXPECT_GT(year.angle_rad, 0.0);
  EXPECT_GT(year.distance_relative, 0.0);
}

TEST(environment_sun_track, ExactAtTheKnotsAndIndependentOfThePreviousCalls) {
  const UtcTime epoch = UtcFromCalendar(2020, 3, 20, 3, 49);
  InterpolatedSun forward(epoch);
  for (int j = 0; j <= 6; ++j) {
    const double t = j * kSunKnotSpacing_s;
    EXPECT_EQ(forward.At(t).r_Sun_I_m, LowPrecisionSunPosition(epoch.PlusSeconds(t)).r_Sun_I_m) << j;
  }
  // The same instants read in another order (backwards, with jumps) give the same bits.
  InterpolatedSun stepping(epoch), jumping(epoch);
  std::vector<Eigen::Vector3d> by_step;
  for (double t = 0.0; t <= 3000.0; t += 0.5) by_step.push_back(stepping.At(t).r_Sun_I_m);
  for (std::size_t i = by_step.size(); i-- > 0;) {
    ASSERT_EQ(jumping.At(0.5 * static_cast<double>(i)).r_Sun_I_m, by_step[i]) << i;
  }
}

}  // namespace
}  // namespace magsim
