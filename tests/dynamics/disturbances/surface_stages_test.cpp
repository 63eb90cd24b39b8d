// The aerodynamic and solar-radiation disturbance stages as the closed loop calls them (a
// DisturbanceInputs built by hand). Truth sources: the flat-plate drag formula worked out by hand
// at a known attitude, F = −½ ρ |v_rel|² C_D A (n̂·v̂) v̂ with v_rel = v − ω⊕ ẑ × r, τ = r_cp × F, its
// sign stated separately (F against the motion through the air); Vallado Table 8-4's tabulated
// density at a band's base height (500 km: 6.967e-13 kg/m³); the box invariant Σ f_i r_i ∥ v̂ (a
// box of uniform coefficients with its centre of mass at the geometric centre feels no surface
// torque, from the flow or from the Sun, at any attitude); the black-plate and mirror SRP closed
// forms F = −P A cos θ ŝ and F = −2 P A cos² θ n̂ with P = Φ/c at 1 au; ν = 0 (umbra) gives zero.
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/elementary_rotations.hpp"
#include "dynamics/disturbances/aerodynamic_disturbance.hpp"
#include "dynamics/disturbances/solar_radiation_disturbance.hpp"
#include "dynamics/disturbances/srp_torque.hpp"
#include "dynamics/disturbances/surfaces.hpp"

namespace magsim {
namespace {

// Rows: x_B = ŷ_I, y_B = ẑ_I, z_B = x̂_I (a known attitude with a simple v_B).
const Eigen::Matrix3d kR_BI = (Eigen::Matrix3d() << 0, 1, 0, 0, 0, 1, 1, 0, 0).finished();
const double kR_m = kWgs84SemiMajorAxis_m + 500e3;  // over the equator: geodetic height 500 km exactly
const Eigen::Vector3d kr_I_m(kR_m, 0.0, 0.0);
constexpr double kV_m_s = 7612.6, kInclination_rad = 50.0 * kDegToRad;
const Eigen::Vector3d kv_I_m_s(0.0, kV_m_s * std::cos(kInclination_rad), kV_m_s * std::sin(kInclination_rad));
const Eigen::Vector3d kZeroField = Eigen::Vector3d::Zero();

// A plate facing +x_B with its centre of pressure behind and above the centre of mass.
Facet Plate(double specular = 0.0) {
  Facet f;
  f.area_m2 = 0.2;
  f.normal_B = Eigen::Vector3d::UnitX();
  f.r_cp_B_m = Eigen::Vector3d(-0.3, 0.0, 0.1);
  f.drag_coefficient = 2.2;
  f.specular = specular;
  return f;
}

AtmosphereConfig Constant(double rho_kg_m3) {
  AtmosphereConfig a;
  a.model = AtmosphereModel::kConstant;
  a.constant_density_kg_m3 = rho_kg_m3;
  return a;
}

// The inputs with the satellite-to-Sun direction and distance filled in from r and r_Sun, as the
// environment computes them.
DisturbanceInputs WithSun(DisturbanceInputs in) {
  in.sun_distance_m = (in.r_Sun_I_m - in.r_I_m).norm();
  in.sun_direction_I = (in.r_Sun_I_m - in.r_I_m) / in.sun_distance_m;
  return in;
}

// The plate's drag torque by hand for density rho at kr_I, kv_I, kR_BI.
Eigen::Vector3d PlateTorqueByHand(double rho_kg_m3) {
  // ω⊕ ẑ × (R, 0, 0) = (0, ω⊕ R, 0); the rows of kR_BI pick (y, z, x) of v_rel.
  const double vx = kV_m_s * std::cos(kInclination_rad) - kEarthRotationRate_rad_s * kR_m;
  const double vy = kV_m_s * std::sin(kInclination_rad);
  const double V = std::hypot(vx, vy);
  const double cos_incidence = vx / V;  // n̂ = x̂_B
  const double k = 0.5 * rho_kg_m3 * V * V * 2.2 * 0.2 * cos_incidence;
  const double Fx = -k * vx / V, Fy = -k * vy / V;  // F = −k v̂ (F_z = 0)
  // τ = (c_x, 0, c_z) × (F_x, F_y, 0) = (−c_z F_y, c_z F_x, c_x F_y).
  return {-0.1 * Fy, 0.1 * Fx, -0.3 * Fy};
}

TEST(disturbances_surface_stages, AerodynamicStageOnAPlateMatchesTheHandFormulaWithSign) {
  const Facet plate = Plate();
  const AerodynamicDisturbance stage({plate}, Constant(1e-12));
  const DisturbanceInputs in{kR_BI, kr_I_m, kZeroField, kv_I_m_s, Eigen::Vector3d::Zero(), 1.0, 0.0};
  const Eigen::Vector3d tau = stage.Torque_B_Nm(in);
  const Eigen::Vector3d expected = PlateTorqueByHand(1e-12);
  EXPECT_LT((tau - expected).norm(), 1e-14 * expected.norm()) << tau.transpose() << " vs " << expected.transpose();
  // Sign, stated on its own: the drag pushes the plate towards −x_B (against the flow), so a centre of
  // pressure above (+z_B) the centre of mass gives a negative torque about y_B.
  EXPECT_LT(tau.y(), 0.0);
  EXPECT_GT(tau.norm(), 1e-9);  // not a trivial zero: ~5e-8 N·m here
}

TEST(disturbances_surface_stages, ExponentialAtmosphereAtABaseHeightGivesTheTabulatedDensity) {
  const AerodynamicDisturbance stage({Plate()}, AtmosphereConfig{});  // exponential (Table 8-4)
  const DisturbanceInputs in{kR_BI, kr_I_m, kZeroField, kv_I_m_s, Eigen::Vector3d::Zero(), 1.0, 0.0};
  const Eigen::Vector3d expected = PlateTorqueByHand(6.967e-13);  // Table 8-4, h₀ = 500 km
  EXPECT_LT((stage.Torque_B_Nm(in) - expected).norm(), 1e-9 * expected.norm());
}

TEST(disturbances_surface_stages, ThePlateInItsOwnWakeFeelsNoDrag) {
  Facet back = Plate();
  back.normal_B = -Eigen::Vector3d::UnitX();
  const AerodynamicDisturbance stage({back}, Constant(1e-12));
  const DisturbanceInputs in{kR_BI, kr_I_m, kZeroField, kv_I_m_s, Eigen::Vector3d::Zero(), 1.0, 0.0};
  EXPECT_EQ(stage.Torque_B_Nm(in), Eigen::Vector3d::Zero());
}

TEST(disturbances_surface_stages, ABoxWithItsCentreOfMassAtTheCentreFeelsNoSurfaceTorque) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  const std::array<Facet, 6> box6 = BoxFacets({0.1, 0.1, 0.34}, Eigen::Vector3d::Zero(), {2.2, 0.3, 0.2});
  const std::vector<Facet> box(box6.begin(), box6.end());
  const AerodynamicDisturbance aero(box, Constant(1e-12));
  const SolarRadiationDisturbance srp(box);
  const Eigen::Vector3d r_Sun_I_m = kr_I_m + Eigen::Vector3d(0.3, 0.8, -0.5).normalized() * kAstronomicalUnit_m;
  // Scales of the single-face torques: ½ρV²·C_D·A·d and P·A·d.
  const double aero_scale = 0.5 * 1e-12 * kV_m_s * kV_m_s * 2.2 * 0.034 * 0.17;
  const double srp_scale = 4.5e-6 * 0.034 * 0.17;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Matrix3d R_BI = R1(angle(rng)) * R2(angle(rng)) * R3(angle(rng));
    const DisturbanceInputs in = WithSun({R_BI, kr_I_m, kZeroField, kv_I_m_s, r_Sun_I_m, 1.0, static_cast<double>(i)});
    EXPECT_LT(aero.Torque_B_Nm(in).norm(), 1e-14 * aero_scale) << i;
    EXPECT_LT(srp.Torque_B_Nm(in).norm(), 1e-14 * srp_scale) << i;
  }
}

TEST(disturbances_surface_stages, SrpOnABlackPlateAndAMirrorMatchTheClosedForms) {
  // The Sun 1 au away along ŷ_I, so ŝ_B = kR_BI ŷ_I = x̂_B = n̂ (cos θ = 1) and P = Φ/c.
  const Eigen::Vector3d r_Sun_I_m = kr_I_m + Eigen::Vector3d::UnitY() * kAstronomicalUnit_m;
  const double P = kSolarIrradianceAt1Au_W_m2 / kSpeedOfLight_m_s;
  const Eigen::Vector3d cp(-0.3, 0.0, 0.1);
  for (const double specular : {0.0, 1.0}) {
    const SolarRadiationDisturbance stage({Plate(specular)});
    const DisturbanceInputs in = WithSun({kR_BI, kr_I_m, kZeroField, kv_I_m_s, r_Sun_I_m, 1.0, 0.0});
    // Black: F = −P A ŝ; mirror: F = −2 P A n̂; here both along −x̂_B.
    const Eigen::Vector3d F(-(specular == 0.0 ? 1.0 : 2.0) * P * 0.2, 0.0, 0.0);
    const Eigen::Vector3d expected = cp.cross(F);
    EXPECT_LT((stage.Torque_B_Nm(in) - expected).norm(), 1e-14 * expected.norm()) << specular;
  }
}

TEST(disturbances_surface_stages, SrpIsZeroInTheUmbraAndScalesWithTheIlluminatedFraction) {
  const Eigen::Vector3d r_Sun_I_m = kr_I_m + Eigen::Vector3d::UnitY() * kAstronomicalUnit_m;
  const SolarRadiationDisturbance stage({Plate()});
  const auto torque = [&](double nu) {
    return stage.Torque_B_Nm(WithSun({kR_BI, kr_I_m, kZeroField, kv_I_m_s, r_Sun_I_m, nu, 0.0}));
  };
  EXPECT_EQ(torque(0.0), Eigen::Vector3d::Zero());  // umbra
  ASSERT_GT(torque(1.0).norm(), 1e-8);
  EXPECT_LT((torque(0.25) - 0.25 * torque(1.0)).norm(), 1e-15 * torque(1.0).norm());  // penumbra: linear in ν
}

TEST(disturbances_surface_stages, RegistryBuildsTheSurfaceStagesOnlyWhenSwitchedOnAndSaysWhoReadsTheSun) {
  const Eigen::Matrix3d J = Eigen::Vector3d(30, 40, 20).asDiagonal();
  const std::vector<Facet> facets{Plate()};
  DisturbanceConfig off;
  for (const DisturbanceEntry& d : kDisturbances) {
    EXPECT_EQ(d.make({off, J, facets, AtmosphereConfig{}}), nullptr) << d.name;
    EXPECT_FALSE(d.reads_sun({off, J, facets, AtmosphereConfig{}})) << d.name;
  }
  DisturbanceConfig on;
  on.aerodynamic = on.solar_radiation = true;
  AtmosphereConfig hp;
  hp.model = AtmosphereModel::kHarrisPriester;
  int sun_readers_exponential = 0, sun_readers_hp = 0;
  for (const DisturbanceEntry& d : kDisturbances) {
    sun_readers_exponential += d.reads_sun({on, J, facets, AtmosphereConfig{}});
    sun_readers_hp += d.reads_sun({on, J, facets, hp});
  }
  EXPECT_EQ(sun_readers_exponential, 1);  // SRP only
  EXPECT_EQ(sun_readers_hp, 2);           // SRP and the diurnal bulge
  // The stage the registry builds is the hand formula's.
  const DisturbanceConfig aero_only = [] { DisturbanceConfig c; c.aerodynamic = true; return c; }();
  for (const DisturbanceEntry& d : kDisturbances) {
    const auto stage = d.make({aero_only, J, facets, Constant(1e-12)});
    if (!stage) continue;
    EXPECT_EQ(d.column, "aero");
    const Eigen::Vector3d tau = stage->Torque_B_Nm({kR_BI, kr_I_m, kZeroField, kv_I_m_s, Eigen::Vector3d::Zero(), 1.0, 0.0});
    EXPECT_LT((tau - PlateTorqueByHand(1e-12)).norm(), 1e-14 * tau.norm());
  }
}

}  // namespace
}  // namespace magsim
