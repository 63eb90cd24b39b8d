#include "environment/shadow.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "environment/sun.hpp"

namespace magsim {
namespace {

constexpr double kEarthRadius_m = kWgs84SemiMajorAxis_m;

double ClampedAsin(double x) { return std::asin(std::clamp(x, -1.0, 1.0)); }
double ClampedAcos(double x) { return std::acos(std::clamp(x, -1.0, 1.0)); }

// A circular segment of half-angle α (seen from the circle's centre) has area R² (α − sin α cos α).
// Below 0.01 rad the difference would cancel most digits: there the Taylor series
// (2/3) α³ − (2/15) α⁵ + (4/315) α⁷ − (2/2835) α⁹ (next term < 4e-21 relative).
double SegmentAreaOverRadiusSquared(double alpha) {
  if (alpha < 1e-2) {
    const double a2 = alpha * alpha;
    return alpha * a2 * (2.0 / 3.0 - a2 * (2.0 / 15.0 - a2 * (4.0 / 315.0 - a2 * (2.0 / 2835.0))));
  }
  return alpha - std::sin(alpha) * std::cos(alpha);
}

}  // namespace

double IlluminatedFractionCylindrical(const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m) {
  const Eigen::Vector3d s_hat = r_Sun_I_m.normalized();
  const double along_m = r_sat_I_m.dot(s_hat);
  if (along_m >= 0.0) return 1.0;  // on the Sun's side of the terminator plane
  return (r_sat_I_m - along_m * s_hat).squaredNorm() < kEarthRadius_m * kEarthRadius_m ? 0.0 : 1.0;
}

double IlluminatedFractionConical(const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m) {
  // The satellite's place against the Sun line: `along` towards the Sun, rho off the line [m].
  const double d_m = r_Sun_I_m.norm();
  const double along_m = r_sat_I_m.dot(r_Sun_I_m) / d_m;
  const double r2_m2 = r_sat_I_m.squaredNorm();
  const double rho_m = std::sqrt(std::max(0.0, r2_m2 - along_m * along_m));
  const double s_p = (kSunRadius_m + kEarthRadius_m) / d_m;  // sin of the penumbra cone's half-angle
  if (s_p < 0.01) {
    // 1e-6 rad of the satellite's distance (and 1 m): far above the rounding of the discs' angles.
    const double margin_m = 1.0 + 1e-6 * std::sqrt(r2_m2);
    // The penumbra cone's radius R⊕ / cos f − along tan f, bounded above with 1/cos f ≤ 1 + s²,
    // s ≤ tan f ≤ s (1 + s²) (s = sin f ≤ 0.01).
    const double penumbra_radius_m =
        kEarthRadius_m * (1.0 + s_p * s_p) - along_m * (along_m >= 0.0 ? s_p : s_p * (1.0 + s_p * s_p));
    if (rho_m > penumbra_radius_m + margin_m) return 1.0;
    // Behind the Earth, the umbra cone's radius R⊕ / cos f_u − |along| tan f_u, bounded below.
    const double s_u = (kSunRadius_m - kEarthRadius_m) / d_m;
    if (along_m < 0.0 && rho_m < kEarthRadius_m + along_m * s_u * (1.0 + s_u * s_u) - margin_m) return 0.0;
  }
  return IlluminatedFractionConicalDiscs(r_sat_I_m, r_Sun_I_m);
}

double IlluminatedFractionConicalDiscs(const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m) {
  const Eigen::Vector3d to_sun_m = r_Sun_I_m - r_sat_I_m;
  const double r_m = r_sat_I_m.norm();
  const double d_m = to_sun_m.norm();
  const double a = ClampedAsin(kSunRadius_m / d_m);
  const double b = ClampedAsin(kEarthRadius_m / r_m);
  const double c = ClampedAcos(-r_sat_I_m.dot(to_sun_m) / (r_m * d_m));
  const double outer_gap = a + b - c;  // > 0: the discs overlap
  if (!(outer_gap > 0.0)) return 1.0;
  if (c <= b - a) return 0.0;
  if (c <= a - b) return 1.0 - (b * b) / (a * a);
  // The chord through both limb crossings lies at x from the Sun's centre towards the Earth's, half
  // length y. a ∓ x as products of the gaps to the two tangencies keep their digits where the discs
  // barely touch (a + b − c → 0) or the Sun barely shows (c − b + a → 0).
  const double a_minus_x = outer_gap * (b + c - a) / (2.0 * c);
  const double a_plus_x = (c - b + a) * (a + b + c) / (2.0 * c);
  const double x = 0.5 * (a_plus_x - a_minus_x);
  const double y = std::sqrt(a_minus_x * a_plus_x);
  // The hidden lens = the Sun's segment beyond the chord + the Earth's segment on the Sun's side.
  const double hidden = (SegmentAreaOverRadiusSquared(std::atan2(y, x)) +
                         (b * b) / (a * a) * SegmentAreaOverRadiusSquared(std::atan2(y, c - x))) /
                        kPi;
  return std::clamp(1.0 - hidden, 0.0, 1.0);
}

double IlluminatedFraction(ShadowModel model, const Eigen::Vector3d& r_sat_I_m, const Eigen::Vector3d& r_Sun_I_m) {
  return model == ShadowModel::kCylindrical ? IlluminatedFractionCylindrical(r_sat_I_m, r_Sun_I_m)
                                            : IlluminatedFractionConical(r_sat_I_m, r_Sun_I_m);
}

}  // namespace magsim
