#include "environment/sun_track.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace magsim {

SunPosition InterpolatedSun::At(double t_s) {
  const long long j = static_cast<long long>(std::floor(t_s / kSunKnotSpacing_s));
  if (!have_knots_ || j != knot_) {
    const auto at_knot = [&](long long i) {
      return LowPrecisionSunPosition(epoch_.PlusSeconds(static_cast<double>(i) * kSunKnotSpacing_s)).r_Sun_I_m;
    };
    // Moving on to the next interval keeps the knot both intervals share: one ephemeris call per Δ.
    r0_I_m_ = have_knots_ && j == knot_ + 1 ? r1_I_m_ : at_knot(j);
    r1_I_m_ = at_knot(j + 1);
    d0_m_ = r0_I_m_.norm();
    d1_m_ = r1_I_m_.norm();
    knot_ = j;
    have_knots_ = true;
  }
  const double fraction = (t_s - static_cast<double>(j) * kSunKnotSpacing_s) / kSunKnotSpacing_s;
  if (fraction == 0.0) return {r0_I_m_, d0_m_ / kAstronomicalUnit_m};  // at the knot: the ephemeris itself
  const Eigen::Vector3d chord_I_m = r0_I_m_ + fraction * (r1_I_m_ - r0_I_m_);
  const double d_m = d0_m_ + fraction * (d1_m_ - d0_m_);
  return {(d_m / chord_I_m.norm()) * chord_I_m, d_m / kAstronomicalUnit_m};
}

}  // namespace magsim
