// Truth sources: closed-form geometry of a circular equatorial orbit with the Sun in its plane —
// the cylinder's half-angle asin(R⊕/r), and the cones tangent to both spheres (penumbra: inner
// tangents, vertex between the bodies, sin α_p = (R☉ + R⊕)/d; umbra: outer tangents, vertex behind
// the Earth, sin α_u = (R☉ − R⊕)/d), which the satellite crosses at angles φ_p = asin(R⊕/r) + α_p and
// φ_u = asin(R⊕/r) − α_u from the anti-Sun direction; an independent numerical integral of the
// overlap of the two flat discs (the conical model's own geometry); an independent 1-D quadrature of
// the exact fraction of the Sun's spherical cap hidden by the Earth's (which measures the flat-disc
// approximation); invariants (ν = 1 in full sun, 0 in the umbra, monotone through the penumbra); the
// disc overlap without the quick exits, for the exits.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "environment/shadow.hpp"
#include "environment/sun.hpp"
#include "orbits/orbit.hpp"

namespace magsim {
namespace {

constexpr double kEarthRadius_m = kWgs84SemiMajorAxis_m;
const Eigen::Vector3d kSun_I_m(kAstronomicalUnit_m, 0.0, 0.0);  // in the equatorial plane, along x

CircularOrbit EquatorialOrbit(double altitude_m) {
  CircularOrbitParameters p;
  p.altitude_m = altitude_m;
  return CircularOrbit(p);
}

// The first x in [lo, hi] where `crossed` becomes true (crossed(lo) false, crossed(hi) true), by
// bisection down to adjacent doubles.
double FirstCrossing(double lo, double hi, const std::function<bool(double)>& crossed) {
  EXPECT_FALSE(crossed(lo));
  EXPECT_TRUE(crossed(hi));
  for (;;) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) return mid;
    (crossed(mid) ? hi : lo) = mid;
  }
}

TEST(environment_shadow, CylindricalEntryAndExitTimesMatchTheHalfAngleAsinROverR) {
  for (double altitude_m : {300e3, 500e3, 800e3, 2000e3}) {
    const CircularOrbit orbit = EquatorialOrbit(altitude_m);
    const double n = orbit.mean_motion_rad_s();
    const auto in_shadow = [&](double t_s) { return IlluminatedFractionCylindrical(orbit.At(t_s).r_I_m, kSun_I_m) == 0.0; };
    const auto sunlit = [&](double t_s) { return !in_shadow(t_s); };
    const double half_angle = std::asin(kEarthRadius_m / orbit.radius_m());
    const double entry_s = FirstCrossing(0.5 * kPi / n, kPi / n, in_shadow);
    const double exit_s = FirstCrossing(kPi / n, 1.5 * kPi / n, sunlit);
    // The bisection ends at adjacent doubles (~5e-13 s); 1e-6 s allows for the orbit's round-off in u = n t.
    EXPECT_NEAR(entry_s, (kPi - half_angle) / n, 1e-6) << altitude_m;
    EXPECT_NEAR(exit_s, (kPi + half_angle) / n, 1e-6) << altitude_m;
    if (altitude_m == 500e3) {
      std::printf("cylindrical, 500 km equatorial: eclipse %.3f s of %.3f s (closed form %.3f s)\n", exit_s - entry_s,
                  2.0 * kPi / n, 2.0 * half_angle / n);
    }
  }
}

struct ConeAngles {
  double penumbra_rad;  // φ_p from the anti-Sun direction
  double umbra_rad;     // φ_u
};

ConeAngles ClosedFormConeAngles(double radius_m, double sun_distance_m) {
  const double base = std::asin(kEarthRadius_m / radius_m);
  return {base + std::asin((kSunRadius_m + kEarthRadius_m) / sun_distance_m),
          base - std::asin((kSunRadius_m - kEarthRadius_m) / sun_distance_m)};
}

Eigen::Vector3d EquatorialPosition(double radius_m, double u_rad) {
  return radius_m * Eigen::Vector3d(std::cos(u_rad), std::sin(u_rad), 0.0);
}

TEST(environment_shadow, ConicalPenumbraAndUmbraBoundariesMatchTheTangentCones) {
  double max_error_rad = 0.0;
  for (double altitude_m : {300e3, 500e3, 800e3, 2000e3, 20000e3}) {
    const double r_m = kEarthRadius_m + altitude_m;
    const ConeAngles cones = ClosedFormConeAngles(r_m, kSun_I_m.norm());
    // u measured from the sub-solar point; the anti-Sun direction is u = π.
    const auto nu = [&](double u) { return IlluminatedFractionConical(EquatorialPosition(r_m, u), kSun_I_m); };
    const double penumbra_entry = FirstCrossing(0.5 * kPi, kPi, [&](double u) { return nu(u) < 1.0; });
    const double umbra_entry = FirstCrossing(0.5 * kPi, kPi, [&](double u) { return nu(u) == 0.0; });
    EXPECT_NEAR(kPi - penumbra_entry, cones.penumbra_rad, 1e-10) << altitude_m;
    EXPECT_NEAR(kPi - umbra_entry, cones.umbra_rad, 1e-10) << altitude_m;
    max_error_rad = std::max({max_error_rad, std::fabs(kPi - penumbra_entry - cones.penumbra_rad),
                              std::fabs(kPi - umbra_entry - cones.umbra_rad)});
    // The cylinder's boundary lies between the two cones.
    const double cylinder = std::asin(kEarthRadius_m / r_m);
    EXPECT_LT(cones.umbra_rad, cylinder);
    EXPECT_GT(cones.penumbra_rad, cylinder);
    if (altitude_m == 500e3) {
      const double n = EquatorialOrbit(altitude_m).mean_motion_rad_s();
      std::printf("conical, 500 km equatorial: penumbra %.2f s at each end, umbra %.2f s\n",
                  (cones.penumbra_rad - cones.umbra_rad) / n, 2.0 * cones.umbra_rad / n);
    }
  }
  std::printf("conical edges vs tangent cones, 300-20000 km: max %.2e rad\n", max_error_rad);
}

// The apparent radii and separation at satellite position r (as the model defines them).
struct DiscGeometry {
  double a, b, c;
};
DiscGeometry Geometry(const Eigen::Vector3d& r_m) {
  const Eigen::Vector3d to_sun = kSun_I_m - r_m;
  return {std::asin(kSunRadius_m / to_sun.norm()), std::asin(kEarthRadius_m / r_m.norm()),
          std::acos(-r_m.dot(to_sun) / (r_m.norm() * to_sun.norm()))};
}

// The hidden fraction of the Sun's disc by quadrature over circles of radius ρ about the Sun's
// centre: `blocked_half_angle(ρ)` is the half-arc of that circle inside the Earth's disc and
// `weight(ρ)` its length element (ρ on the plane, sin ρ on the sphere). The half-arc has a square-root
// edge at ρ* = |c − b|, where the circle touches the Earth's limb; below it the circle is wholly
// outside (c > b) or inside (c < b). Above it the substitution ρ = ρ* + (a − ρ*) t² smooths the
// integrand for the midpoint rule.
double HiddenFraction(const DiscGeometry& g, const std::function<double(double)>& blocked_half_angle,
                      const std::function<double(double)>& weight, double disc_measure) {
  constexpr int kSteps = 40000;
  const double rho_star = std::min(std::fabs(g.c - g.b), g.a);
  double hidden = 0.0;
  if (g.c < g.b) {  // the inner circles are wholly hidden
    for (int i = 0; i < kSteps; ++i) hidden += 2.0 * kPi * weight(rho_star * (i + 0.5) / kSteps) * rho_star / kSteps;
  }
  for (int i = 0; i < kSteps; ++i) {
    const double t = (i + 0.5) / kSteps;
    const double rho = rho_star + (g.a - rho_star) * t * t;
    hidden += 2.0 * blocked_half_angle(rho) * weight(rho) * 2.0 * (g.a - rho_star) * t / kSteps;
  }
  return hidden / disc_measure;
}

// Independent of the model's lens formula: the flat discs (the model's own geometry), where the
// circle of radius ρ meets the Earth's limb at cos φ₀ = (ρ² + c² − b²) / (2 ρ c).
double FlatDiscIlluminatedFraction(const DiscGeometry& g) {
  const auto half_angle = [&](double rho) {
    return std::acos(std::clamp((rho * rho + g.c * g.c - g.b * g.b) / (2.0 * rho * g.c), -1.0, 1.0));
  };
  return 1.0 - HiddenFraction(g, half_angle, [](double rho) { return rho; }, kPi * g.a * g.a);
}

// The exact spherical geometry: solid angles on the unit sphere, cos φ₀ = (cos b − cos c cos ρ) /
// (sin c sin ρ) (spherical law of cosines), the Sun's cap measuring 2π (1 − cos a).
double SphericalCapIlluminatedFraction(const DiscGeometry& g) {
  const auto half_angle = [&](double rho) {
    return std::acos(
        std::clamp((std::cos(g.b) - std::cos(g.c) * std::cos(rho)) / (std::sin(g.c) * std::sin(rho)), -1.0, 1.0));
  };
  return 1.0 - HiddenFraction(g, half_angle, [](double rho) { return std::sin(rho); }, 2.0 * kPi * (1.0 - std::cos(g.a)));
}

TEST(environment_shadow, PenumbraFractionEqualsTheNumericalDiscOverlapIntegral) {
  double max_flat_error = 0.0, max_sphere_error = 0.0;
  for (double altitude_m : {300e3, 500e3, 800e3, 2000e3}) {
    const double r_m = kEarthRadius_m + altitude_m;
    const ConeAngles cones = ClosedFormConeAngles(r_m, kSun_I_m.norm());
    for (int k = 1; k < 40; ++k) {
      const double phi = cones.umbra_rad + (cones.penumbra_rad - cones.umbra_rad) * k / 40.0;
      const Eigen::Vector3d r = EquatorialPosition(r_m, kPi - phi);
      const double nu = IlluminatedFractionConical(r, kSun_I_m);
      ASSERT_GT(nu, 0.0);
      ASSERT_LT(nu, 1.0);
      max_flat_error = std::max(max_flat_error, std::fabs(nu - FlatDiscIlluminatedFraction(Geometry(r))));
      max_sphere_error = std::max(max_sphere_error, std::fabs(nu - SphericalCapIlluminatedFraction(Geometry(r))));
    }
  }
  std::printf("penumbra: |nu - flat-disc integral| <= %.2e, |nu - spherical-cap integral| <= %.2e\n",
              max_flat_error, max_sphere_error);
  // The quadrature (midpoint rule on a smooth integrand, 4e4 steps) is good to ~2e-10.
  EXPECT_LT(max_flat_error, 1e-9);
  // The model's flat-disc approximation against the exact spherical geometry (the header's figure).
  EXPECT_LT(max_sphere_error, 2e-3);
}

TEST(environment_shadow, FullSunDeepUmbraAndMonotoneThroughThePenumbra) {
  const double r_m = kEarthRadius_m + 500e3;
  const ConeAngles cones = ClosedFormConeAngles(r_m, kSun_I_m.norm());
  for (double u : {0.0, 0.5 * kPi, -0.5 * kPi, kPi - cones.penumbra_rad - 1e-6}) {
    EXPECT_EQ(IlluminatedFractionConical(EquatorialPosition(r_m, u), kSun_I_m), 1.0) << u;
    EXPECT_EQ(IlluminatedFractionCylindrical(EquatorialPosition(r_m, u), kSun_I_m), 1.0) << u;
  }
  for (double u : {kPi, kPi - cones.umbra_rad + 1e-6, kPi + 0.5 * cones.umbra_rad}) {
    EXPECT_EQ(IlluminatedFractionConical(EquatorialPosition(r_m, u), kSun_I_m), 0.0) << u;
    EXPECT_EQ(IlluminatedFraction(ShadowModel::kCylindrical, EquatorialPosition(r_m, u), kSun_I_m), 0.0) << u;
  }
  // Entering the shadow (u increasing towards π) the fraction never rises.
  double previous = 1.0;
  const double u_start = kPi - cones.penumbra_rad - 1e-5, u_end = kPi - cones.umbra_rad + 1e-5;
  for (int i = 0; i <= 20000; ++i) {
    const double nu = IlluminatedFraction(ShadowModel::kConical,
                                          EquatorialPosition(r_m, u_start + (u_end - u_start) * i / 20000.0), kSun_I_m);
    ASSERT_LE(nu, previous) << i;
    ASSERT_GE(nu, 0.0);
    previous = nu;
  }
  EXPECT_EQ(previous, 0.0);
}

// The quick exits of IlluminatedFractionConical (full sun outside the penumbra cone, umbra inside
// the umbra cone) return exactly what the disc overlap returns. Truth: the overlap itself
// (IlluminatedFractionConicalDiscs, tested above against the tangent cones and the quadrature),
// bit for bit, at random places from 200 km to GEO and, where the exits could go wrong, at places
// within a few margins of both cones' edges (the exact cone radii R⊕/cos f ∓ along tan f).
TEST(environment_shadow, QuickExitsGiveExactlyTheDiscOverlap) {
  std::mt19937_64 rng(29);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto unit = [&] { return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized(); };
  int compared = 0, partial = 0, near_edges = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const Eigen::Vector3d s_hat = unit();
    const double d_m = (0.983 + 0.034 * u(rng)) * kAstronomicalUnit_m;
    const Eigen::Vector3d r_Sun = d_m * s_hat;
    Eigen::Vector3d r;
    if (trial % 2 == 0) {  // anywhere
      r = (kEarthRadius_m + 200e3 + u(rng) * 36e6) * unit();
    } else {  // near an edge: the penumbra cone's (odd halves) or the umbra cone's
      const Eigen::Vector3d across = (unit() - s_hat * s_hat.dot(unit())).normalized();
      const Eigen::Vector3d side = (across - s_hat * s_hat.dot(across)).normalized();
      const double along = -(u(rng) * 4e7) + (trial % 4 == 1 ? 2e6 * u(rng) : 0.0);
      const double sin_f = (trial % 4 == 1 ? kSunRadius_m + kEarthRadius_m : kSunRadius_m - kEarthRadius_m) / d_m;
      const double cos_f = std::sqrt(1.0 - sin_f * sin_f), tan_f = sin_f / cos_f;
      const double edge_m = trial % 4 == 1 ? kEarthRadius_m / cos_f - along * tan_f : kEarthRadius_m / cos_f + along * tan_f;
      r = along * s_hat + (edge_m + (u(rng) - 0.5) * 2e3) * side;  // within ±1 km of the edge
      if (r.norm() < kEarthRadius_m + 1e3) continue;
      ++near_edges;
    }
    const double reference = IlluminatedFractionConicalDiscs(r, r_Sun);
    ASSERT_EQ(IlluminatedFractionConical(r, r_Sun), reference) << trial << " r = " << r.transpose();
    partial += reference > 0.0 && reference < 1.0;
    ++compared;
  }
  std::printf("quick exits: %d places (%d near the cones' edges), %d in the penumbra\n", compared, near_edges, partial);
  EXPECT_GT(near_edges, 50000);
  EXPECT_GT(partial, 1000);  // the edges were sampled where the overlap decides
}

TEST(environment_shadow, StaysAFractionInsideTheEarth) {
  // Outside the documented range (|r| < R⊕) the clamps keep the result a number in [0, 1].
  for (const Eigen::Vector3d& r : {Eigen::Vector3d(-0.5 * kEarthRadius_m, 0.0, 0.0),
                                   Eigen::Vector3d(0.5 * kEarthRadius_m, 1e3, 0.0)}) {
    const double nu = IlluminatedFractionConical(r, kSun_I_m);
    EXPECT_TRUE(std::isfinite(nu));
    EXPECT_GE(nu, 0.0);
    EXPECT_LE(nu, 1.0);
  }
}

}  // namespace
}  // namespace magsim
