// Truth sources: the closed forms of a flat plate in sunlight at incidence θ — a perfect mirror
// (ρ_s = 1) is pushed along −n̂ with 2 P A cos²θ, a black plate (all absorbed) along −ŝ with P A cos θ,
// a Lambertian diffuser (ρ_d = 1) with P A cos θ (ŝ + ⅔ n̂) — with P = Φ/c = 1361 W/m² / 299 792 458 m/s
// at 1 au and ∝ 1/d²; no force in the umbra; for a box of uniform surface, zero torque about its
// geometric centre (each face's force acts through its centroid along n̂ and ŝ, and the ŝ parts sum to
// a force through the centre), hence τ = −δ × F for a centre of mass δ off the centre.
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/elementary_rotations.hpp"
#include "dynamics/disturbances/srp_torque.hpp"

namespace magsim {
namespace {

const double kP1au_N_m2 = 1361.0 / 299792458.0;

Facet PlateFacingZ(double specular, double diffuse) {
  Facet f;
  f.area_m2 = 2.0;
  f.normal_B = Eigen::Vector3d::UnitZ();
  f.r_cp_B_m = Eigen::Vector3d(0.3, -0.2, 0.1);
  f.specular = specular;
  f.diffuse = diffuse;
  return f;
}

SunLight LightAt(double theta_rad, double distance_au = 1.0, double nu = 1.0) {
  return {Eigen::Vector3d(std::sin(theta_rad), 0.0, std::cos(theta_rad)), distance_au * kAstronomicalUnit_m, nu};
}

TEST(disturbances_srp, PressureAtOneAuIsTheSolarConstantOverC) {
  EXPECT_NEAR(SolarRadiationPressure_N_m2(kAstronomicalUnit_m), kP1au_N_m2, 1e-21);
  EXPECT_NEAR(SolarRadiationPressure_N_m2(kAstronomicalUnit_m), 4.54e-6, 0.005e-6);
}

TEST(disturbances_srp, MirrorBlackAndLambertPlatesMatchTheirClosedForms) {
  for (double theta_deg : {0.0, 30.0, 60.0, 85.0}) {
    const double theta = theta_deg * kDegToRad, c = std::cos(theta);
    const SunLight light = LightAt(theta);
    const Facet mirror = PlateFacingZ(1.0, 0.0), black = PlateFacingZ(0.0, 0.0), lambert = PlateFacingZ(0.0, 1.0);
    const Eigen::Vector3d F_mirror = -2.0 * kP1au_N_m2 * 2.0 * c * c * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d F_black = -kP1au_N_m2 * 2.0 * c * light.s_B;
    const Eigen::Vector3d F_lambert = -kP1au_N_m2 * 2.0 * c * (light.s_B + (2.0 / 3.0) * Eigen::Vector3d::UnitZ());
    for (const auto& [facet, expected] :
         {std::pair{mirror, F_mirror}, std::pair{black, F_black}, std::pair{lambert, F_lambert}}) {
      const SurfaceLoads loads = SolarRadiationLoads_B(std::span<const Facet>(&facet, 1), light);
      EXPECT_LT((loads.F_B_N - expected).norm(), 1e-15 * expected.norm()) << theta_deg;
      EXPECT_LT((loads.tau_B_Nm - facet.r_cp_B_m.cross(expected)).norm(), 1e-15 * expected.norm()) << theta_deg;
      EXPECT_LT(loads.F_B_N.dot(light.s_B), 0.0);  // pushed away from the Sun
    }
  }
}

TEST(disturbances_srp, NothingInTheUmbraOrOnTheDarkSideAndLinearInTheIlluminatedFraction) {
  const Facet plate = PlateFacingZ(0.3, 0.2);
  const std::span<const Facet> one(&plate, 1);
  EXPECT_EQ(SolarRadiationLoads_B(one, LightAt(0.2, 1.0, 0.0)).F_B_N, Eigen::Vector3d::Zero());
  EXPECT_EQ(SolarRadiationLoads_B(one, LightAt(0.2, 1.0, 0.0)).tau_B_Nm, Eigen::Vector3d::Zero());
  const SunLight edge_on{Eigen::Vector3d::UnitX(), kAstronomicalUnit_m, 1.0};
  EXPECT_EQ(SolarRadiationLoads_B(one, edge_on).F_B_N, Eigen::Vector3d::Zero());
  EXPECT_EQ(SolarRadiationLoads_B(one, LightAt(2.5)).F_B_N, Eigen::Vector3d::Zero());        // from behind
  const SurfaceLoads full = SolarRadiationLoads_B(one, LightAt(0.2));
  const SurfaceLoads part = SolarRadiationLoads_B(one, LightAt(0.2, 1.0, 0.37));
  EXPECT_LT((part.F_B_N - 0.37 * full.F_B_N).norm(), 1e-15 * full.F_B_N.norm());
}

TEST(disturbances_srp, ForceFallsWithTheInverseSquareOfTheSunDistance) {
  const Facet plate = PlateFacingZ(0.3, 0.2);
  const std::span<const Facet> one(&plate, 1);
  const SurfaceLoads at1 = SolarRadiationLoads_B(one, LightAt(0.4));
  for (double d_au : {0.9833, 1.0167, 2.0, 5.2}) {
    const SurfaceLoads at_d = SolarRadiationLoads_B(one, LightAt(0.4, d_au));
    EXPECT_LT((at_d.F_B_N - at1.F_B_N / (d_au * d_au)).norm(), 1e-15 * at1.F_B_N.norm()) << d_au;
  }
}

TEST(disturbances_srp, UniformBoxHasNoTorqueAboutItsCentreAndMinusDeltaCrossFOffIt) {
  SurfaceCoefficients coefficients;
  coefficients.specular = 0.25;
  coefficients.diffuse = 0.35;
  const Eigen::Vector3d d_m(0.1, 0.1, 0.34);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  for (const Eigen::Vector3d& offset_m : {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.02, 0.0, -0.07)}) {
    const std::array<Facet, 6> box = BoxFacets(d_m, offset_m, coefficients);
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::Vector3d s = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
      const SurfaceLoads loads = SolarRadiationLoads_B(box, {s, kAstronomicalUnit_m, 1.0});
      ASSERT_LT((loads.tau_B_Nm + offset_m.cross(loads.F_B_N)).norm(), 1e-15 * loads.F_B_N.norm() + 1e-30) << trial;
    }
  }
}

TEST(disturbances_srp, MakeSunLightPointsFromTheSatelliteToTheSunInBodyAxes) {
  const Eigen::Vector3d r_sat(7e6, 0.0, 0.0);
  const Eigen::Vector3d r_sun = kAstronomicalUnit_m * Eigen::Vector3d(0.3, 0.9, 0.1);
  const Eigen::Matrix3d R_BI = R2(0.4) * R3(-1.1);
  const SunLight light = MakeSunLight(r_sat, r_sun, R_BI, 0.8);
  EXPECT_NEAR(light.sun_distance_m, (r_sun - r_sat).norm(), 1e-3);
  EXPECT_LT((light.s_B - R_BI * (r_sun - r_sat).normalized()).norm(), 1e-15);
  EXPECT_NEAR(light.s_B.norm(), 1.0, 1e-15);
  EXPECT_EQ(light.illuminated_fraction, 0.8);
}

}  // namespace
}  // namespace magsim
