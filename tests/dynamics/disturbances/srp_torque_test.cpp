// Truth sources: the closed forms of a flat plate in sunlight at incidence θ — a perfect mirror
// (ρ_s = 1) is pushed along −n̂ with 2 P A cos²θ, a black plate (all absorbed) along −ŝ with P A cos θ,
// a Lambertian diffuser (ρ_d = 1) with P A cos θ (ŝ + ⅔ n̂) — with P = Φ/c = 1361 W/m² / 299 792 458 m/s
// at 1 au and ∝ 1/d²; no force in the umbra; for a box of uniform surface, zero torque about its
// geometric centre (each face's force acts through its centroid along n̂ and ŝ, and the ŝ parts sum to
// a force through the centre), hence τ = −δ × F for a centre of mass δ off the centre.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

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

// The stages' torque-only sum from precomputed terms. Truths: the mirror, black and Lambert plates'
// closed forms (τ = r_cp × F) and, for arbitrary facets, the per-facet sum of SolarRadiationLoads_B
// (tested above against the closed forms): the terms only regroup that sum.
TEST(disturbances_srp, TorqueFromPrecomputedTermsMatchesThePlatesClosedFormsAndTheFacetSum) {
  for (double theta_deg : {0.0, 30.0, 60.0, 85.0, 120.0}) {
    const double theta = theta_deg * kDegToRad, c = std::max(0.0, std::cos(theta));
    const SunLight light = LightAt(theta);
    const Facet mirror = PlateFacingZ(1.0, 0.0), black = PlateFacingZ(0.0, 0.0), lambert = PlateFacingZ(0.0, 1.0);
    const Eigen::Vector3d F_mirror = -2.0 * kP1au_N_m2 * 2.0 * c * c * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d F_black = -kP1au_N_m2 * 2.0 * c * light.s_B;
    const Eigen::Vector3d F_lambert = -kP1au_N_m2 * 2.0 * c * (light.s_B + (2.0 / 3.0) * Eigen::Vector3d::UnitZ());
    for (const auto& [facet, F] : {std::pair{mirror, F_mirror}, std::pair{black, F_black}, std::pair{lambert, F_lambert}}) {
      const Eigen::Vector3d tau =
          SolarRadiationTorque_B_Nm(SrpTermsOf(std::span<const Facet>(&facet, 1)), light.s_B, kP1au_N_m2);
      EXPECT_LT((tau - facet.r_cp_B_m.cross(F)).norm(), 1e-15 * kP1au_N_m2) << theta_deg;
    }
  }
  std::mt19937_64 rng(23);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // A uniform box: τ = −δ × F about a centre of mass δ off the centre (the invariant above).
  const Eigen::Vector3d offset_m(0.02, 0.0, -0.07);
  const std::array<Facet, 6> box = BoxFacets({0.1, 0.1, 0.34}, offset_m, {2.2, 0.25, 0.35});
  const std::vector<SrpFacetTerms> box_terms = SrpTermsOf(box);
  ASSERT_EQ(box_terms.size(), 3u);  // the faces on each axis share an entry
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d s = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const Eigen::Vector3d F = SolarRadiationLoads_B(box, {s, kAstronomicalUnit_m, 1.0}).F_B_N;
    ASSERT_LT((SolarRadiationTorque_B_Nm(box_terms, s, kP1au_N_m2) + offset_m.cross(F)).norm(), 1e-15 * F.norm()) << trial;
  }
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Facet> facets(1 + trial % 9);
    for (std::size_t k = 0; k < facets.size(); ++k) {
      Facet& f = facets[k];
      f.area_m2 = 0.01 + u(rng);
      // Every third facet opposite the one before it (paired), the others in random directions.
      f.normal_B = k % 3 == 1 ? Eigen::Vector3d(-facets[k - 1].normal_B)
                              : Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
      f.r_cp_B_m = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      f.specular = u(rng);
      f.diffuse = (1.0 - f.specular) * u(rng);
    }
    const std::vector<SrpFacetTerms> terms = SrpTermsOf(facets);
    const Eigen::Vector3d s = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const double d_m = (0.98 + 0.04 * u(rng)) * kAstronomicalUnit_m, nu = u(rng);
    const Eigen::Vector3d expected = SolarRadiationLoads_B(facets, {s, d_m, nu}).tau_B_Nm;
    const Eigen::Vector3d got = SolarRadiationTorque_B_Nm(terms, s, nu * SolarRadiationPressure_N_m2(d_m));
    ASSERT_LT((got - expected).norm(), 1e-14 * kP1au_N_m2) << trial;  // |τ| ≲ P · 9 m² · 1 m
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
