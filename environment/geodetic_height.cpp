#include "environment/geodetic_height.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"

namespace magsim {
namespace {

constexpr double kA = kWgs84SemiMajorAxis_m;
constexpr double kB = kA * (1.0 - kWgs84Flattening);
constexpr double kE2 = kWgs84Flattening * (2.0 - kWgs84Flattening);  // (a² − b²) / a²
constexpr double kE4 = kE2 * kE2;

}  // namespace

double GeodeticHeight_m(const Eigen::Vector3d& r_m) {
  const double p2 = r_m.x() * r_m.x() + r_m.y() * r_m.y();
  const double p = std::sqrt(p2);
  const double z2 = r_m.z() * r_m.z();
  const double F = 54.0 * kB * kB * z2;
  const double G = p2 + (1.0 - kE2) * z2 - kE2 * (kA * kA - kB * kB);
  const double c = kE4 * F * p2 / (G * G * G);
  const double s = std::cbrt(1.0 + c + std::sqrt(c * c + 2.0 * c));
  const double k = s + 1.0 + 1.0 / s;
  const double P = F / (3.0 * k * k * G * G);
  const double Q = std::sqrt(1.0 + 2.0 * kE4 * P);
  // The radicand is a² minus small terms for every point outside ~1000 km of the centre; the clamp
  // only keeps a violated precondition from producing NaN.
  const double radicand = 0.5 * kA * kA * (1.0 + 1.0 / Q) - P * (1.0 - kE2) * z2 / (Q * (1.0 + Q)) - 0.5 * P * p2;
  const double r0 = -P * kE2 * p / (1.0 + Q) + std::sqrt(std::max(0.0, radicand));
  const double p_minus = p - kE2 * r0;
  const double U = std::sqrt(p_minus * p_minus + z2);
  const double V = std::sqrt(p_minus * p_minus + (1.0 - kE2) * z2);
  return U * (1.0 - kB * kB / (kA * V));
}

}  // namespace magsim
