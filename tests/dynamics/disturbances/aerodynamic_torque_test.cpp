// Truth sources: the flat-plate hand formula F = −½ ρ V² C_D A (n̂·v̂) v̂, τ = r_cp × F worked out by
// hand for a plate at a known attitude, with its sign checked against the weathervane behaviour (a
// centre of pressure behind the centre of mass turns the body into the flow); the box's closed forms
// F = −½ ρ V² C_D A_proj v̂ with A_proj = d_y d_z |v̂_x| + d_z d_x |v̂_y| + d_x d_y |v̂_z| and
// τ = ½ ρ V² C_D A_proj (δ × v̂) for a centre of mass δ off the geometric centre (so τ = 0 for δ = 0);
// the co-rotating atmosphere's velocity ω⊕ ẑ × r.
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/elementary_rotations.hpp"
#include "dynamics/disturbances/aerodynamic_torque.hpp"

namespace magsim {
namespace {

constexpr double kRho_kg_m3 = 6.967e-13;  // Vallado Table 8-4 at 500 km
constexpr double kSpeed_m_s = 7600.0;

// A square plate facing +x_B on a boom: its centre of pressure at (x_cp, 0, 0).
Facet Plate(double x_cp_m) {
  Facet f;
  f.area_m2 = 0.5;
  f.normal_B = Eigen::Vector3d::UnitX();
  f.r_cp_B_m = Eigen::Vector3d(x_cp_m, 0.0, 0.0);
  f.drag_coefficient = 2.2;
  return f;
}

AeroFlow FlowAtAngle(double alpha_rad) {
  // The body moves through the air along (cos α, sin α, 0) in body axes.
  return {kSpeed_m_s * Eigen::Vector3d(std::cos(alpha_rad), std::sin(alpha_rad), 0.0), kRho_kg_m3};
}

TEST(disturbances_aero, SinglePlateMatchesTheHandFormulaSignIncluded) {
  const double L_m = 0.4, alpha = 20.0 * kDegToRad;
  const Facet plate = Plate(-L_m);  // behind the centre of mass
  const SurfaceLoads loads = AerodynamicLoads_B(std::span<const Facet>(&plate, 1), FlowAtAngle(alpha));
  // By hand: k = ½ ρ V² C_D A; F = −k cos α (cos α, sin α, 0); τ = (−L, 0, 0) × F = (0, 0, L k cos α sin α).
  const double k_N = 0.5 * kRho_kg_m3 * kSpeed_m_s * kSpeed_m_s * 2.2 * 0.5;
  const Eigen::Vector3d F_expected = -k_N * std::cos(alpha) * Eigen::Vector3d(std::cos(alpha), std::sin(alpha), 0.0);
  const Eigen::Vector3d tau_expected(0.0, 0.0, L_m * k_N * std::cos(alpha) * std::sin(alpha));
  EXPECT_LT((loads.F_B_N - F_expected).norm(), 1e-15 * F_expected.norm());
  EXPECT_LT((loads.tau_B_Nm - tau_expected).norm(), 1e-15 * tau_expected.norm());
  // Drag opposes the motion through the air.
  EXPECT_LT(loads.F_B_N.dot(FlowAtAngle(alpha).v_rel_B_m_s), 0.0);
}

TEST(disturbances_aero, CentreOfPressureBehindTheCentreOfMassTurnsTheBodyIntoTheFlow) {
  // Weathervane: with the centre of pressure behind (x_cp < 0), the torque turns x_B (which points
  // from the centre of pressure to the centre of mass) towards the flight direction v̂, i.e. τ has a
  // positive component along x̂ × v̂; with the centre of pressure ahead it turns x_B away.
  for (double alpha_deg : {-60.0, -20.0, -1.0, 1.0, 20.0, 60.0}) {
    const AeroFlow flow = FlowAtAngle(alpha_deg * kDegToRad);
    const Eigen::Vector3d turn_into_flow = Eigen::Vector3d::UnitX().cross(flow.v_rel_B_m_s.normalized());
    const Facet behind = Plate(-0.4), ahead = Plate(0.4);
    EXPECT_GT(AerodynamicLoads_B(std::span<const Facet>(&behind, 1), flow).tau_B_Nm.dot(turn_into_flow), 0.0) << alpha_deg;
    EXPECT_LT(AerodynamicLoads_B(std::span<const Facet>(&ahead, 1), flow).tau_B_Nm.dot(turn_into_flow), 0.0) << alpha_deg;
    // Turning the body by a small angle about the torque reduces the angle of attack: the flow seen
    // in the turned body, R3-style passive rotation about the torque axis, is closer to x_B.
    const Eigen::Vector3d tau = AerodynamicLoads_B(std::span<const Facet>(&behind, 1), flow).tau_B_Nm;
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(1e-3, tau.normalized()).toRotationMatrix().transpose();
    const double before = std::acos(flow.v_rel_B_m_s.normalized().x());
    const double after = std::acos((turn * flow.v_rel_B_m_s.normalized()).x());
    EXPECT_LT(after, before) << alpha_deg;
  }
}

Eigen::Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
}

TEST(disturbances_aero, BoxLoadsMatchTheProjectedAreaClosedFormAndVanishWithTheCentreOfMassAtTheCentre) {
  const Eigen::Vector3d d_m(0.1, 0.1, 0.34);
  SurfaceCoefficients coefficients;
  coefficients.drag_coefficient = 2.2;
  std::mt19937_64 rng(7);
  for (const Eigen::Vector3d& offset_m : {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.01, -0.02, 0.07)}) {
    const std::array<Facet, 6> box = BoxFacets(d_m, offset_m, coefficients);
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::Vector3d v_hat = RandomUnit(rng);
      const SurfaceLoads loads = AerodynamicLoads_B(box, {kSpeed_m_s * v_hat, kRho_kg_m3});
      const double projected_m2 = d_m.y() * d_m.z() * std::fabs(v_hat.x()) + d_m.z() * d_m.x() * std::fabs(v_hat.y()) +
                                  d_m.x() * d_m.y() * std::fabs(v_hat.z());
      const double K_N = 0.5 * kRho_kg_m3 * kSpeed_m_s * kSpeed_m_s * 2.2 * projected_m2;
      ASSERT_LT((loads.F_B_N + K_N * v_hat).norm(), 1e-14 * K_N);
      // τ = K δ × v̂ (exactly 0 for δ = 0: the face torques cancel in pairs of axes).
      ASSERT_LT((loads.tau_B_Nm - K_N * offset_m.cross(v_hat)).norm(), 1e-15 * K_N) << trial;
    }
  }
}

// The stages' torque-only sum from precomputed terms. Truths: the box's closed form above,
// τ = q C_D A_proj (δ × v̂), and, for arbitrary facets (random normals, centres of pressure and
// coefficients), the per-facet sum of AerodynamicLoads_B (the hand formula, tested above): the
// terms only regroup that sum.
TEST(disturbances_aero, TorqueFromPrecomputedTermsMatchesTheBoxClosedFormAndTheFacetSum) {
  const Eigen::Vector3d d_m(0.1, 0.1, 0.34), offset_m(0.01, -0.02, 0.07);
  const std::array<Facet, 6> box = BoxFacets(d_m, offset_m, {});
  const std::vector<DragFacetTerms> box_terms = DragTermsOf(box);
  ASSERT_EQ(box_terms.size(), 3u);  // the faces on each axis share an entry
  const double q_Pa = 0.5 * kRho_kg_m3 * kSpeed_m_s * kSpeed_m_s;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3d v_hat = RandomUnit(rng);
    const double projected_m2 = d_m.y() * d_m.z() * std::fabs(v_hat.x()) + d_m.z() * d_m.x() * std::fabs(v_hat.y()) +
                                d_m.x() * d_m.y() * std::fabs(v_hat.z());
    const double K_N = q_Pa * 2.2 * projected_m2;
    ASSERT_LT((AerodynamicTorque_B_Nm(box_terms, v_hat, q_Pa) - K_N * offset_m.cross(v_hat)).norm(), 1e-15 * K_N) << trial;

    std::vector<Facet> facets(1 + trial % 9);
    for (std::size_t k = 0; k < facets.size(); ++k) {
      Facet& f = facets[k];
      f.area_m2 = 0.01 + u(rng);
      // Every third facet opposite the one before it (paired), the others in random directions.
      f.normal_B = k % 3 == 1 ? Eigen::Vector3d(-facets[k - 1].normal_B) : RandomUnit(rng);
      f.r_cp_B_m = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      f.drag_coefficient = 4.0 * u(rng);
    }
    const std::vector<DragFacetTerms> terms = DragTermsOf(facets);
    const Eigen::Vector3d expected = AerodynamicLoads_B(facets, {kSpeed_m_s * v_hat, kRho_kg_m3}).tau_B_Nm;
    const Eigen::Vector3d got = AerodynamicTorque_B_Nm(terms, v_hat, q_Pa);
    ASSERT_LT((got - expected).norm(), 1e-14 * (expected.norm() + q_Pa * 1e-3)) << trial;
  }
  // No flow: zero.
  EXPECT_EQ(AerodynamicTorque_B_Nm(box_terms, Eigen::Vector3d::Zero(), 0.0), Eigen::Vector3d::Zero());
}

TEST(disturbances_aero, ForceScalesWithDensityAndTheSquareOfTheSpeed) {
  const std::array<Facet, 6> box = BoxFacets({0.6, 0.6, 0.8}, {0.0, 0.0, 0.05}, {});
  const Eigen::Vector3d v_hat = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const SurfaceLoads base = AerodynamicLoads_B(box, {kSpeed_m_s * v_hat, kRho_kg_m3});
  const SurfaceLoads denser = AerodynamicLoads_B(box, {kSpeed_m_s * v_hat, 3.0 * kRho_kg_m3});
  const SurfaceLoads faster = AerodynamicLoads_B(box, {2.0 * kSpeed_m_s * v_hat, kRho_kg_m3});
  EXPECT_LT((denser.F_B_N - 3.0 * base.F_B_N).norm(), 1e-15 * denser.F_B_N.norm());
  EXPECT_LT((faster.F_B_N - 4.0 * base.F_B_N).norm(), 1e-15 * faster.F_B_N.norm());
  EXPECT_LT((faster.tau_B_Nm - 4.0 * base.tau_B_Nm).norm(), 1e-15 * faster.tau_B_Nm.norm());
}

TEST(disturbances_aero, FacetsInTheirOwnWakeOrWithoutFlowFeelNothing) {
  const Facet plate = Plate(-0.4);
  const std::span<const Facet> one(&plate, 1);
  // Exactly edge-on (n̂·v̂ = 0) or facing backwards.
  for (const Eigen::Vector3d& v_hat : {Eigen::Vector3d(0.0, 1.0, 0.0), Eigen::Vector3d(0.0, 0.0, -1.0),
                                       Eigen::Vector3d(-1.0, 0.0, 0.0), Eigen::Vector3d(-0.6, 0.8, 0.0)}) {
    const SurfaceLoads loads = AerodynamicLoads_B(one, {kSpeed_m_s * v_hat, kRho_kg_m3});
    EXPECT_EQ(loads.F_B_N, Eigen::Vector3d::Zero()) << v_hat.transpose();
    EXPECT_EQ(loads.tau_B_Nm, Eigen::Vector3d::Zero()) << v_hat.transpose();
  }
  EXPECT_EQ(AerodynamicLoads_B(one, {Eigen::Vector3d::Zero(), kRho_kg_m3}).F_B_N, Eigen::Vector3d::Zero());
  EXPECT_EQ(AerodynamicLoads_B(one, {FlowAtAngle(0.0).v_rel_B_m_s, 0.0}).tau_B_Nm, Eigen::Vector3d::Zero());
}

TEST(disturbances_aero, RelativeVelocityRemovesTheCoRotatingAtmosphere) {
  // On the equator at r = R x̂ the air moves at ω⊕ R ŷ (ω⊕ = 2π per sidereal day of 86164.0905 s).
  const double omega = 2.0 * kPi / 86164.0905;
  EXPECT_NEAR(kEarthRotationRate_rad_s, omega, 1e-7 * omega);
  const double R_m = 6878137.0;
  const Eigen::Vector3d v_rel = AtmosphereRelativeVelocity_I_m_s({R_m, 0.0, 0.0}, {0.0, 7612.0, 0.0});
  EXPECT_NEAR(v_rel.y(), 7612.0 - kEarthRotationRate_rad_s * R_m, 1e-9);
  EXPECT_EQ(v_rel.x(), 0.0);
  EXPECT_EQ(v_rel.z(), 0.0);
  // Over the pole the air stands still; off the axis its velocity is horizontal and ⊥ r.
  const Eigen::Vector3d v_pole(7612.0, 0.0, 0.0);
  EXPECT_EQ(AtmosphereRelativeVelocity_I_m_s({0.0, 0.0, R_m}, v_pole), v_pole);
  const Eigen::Vector3d r(3e6, -4e6, 4.5e6), v(1e3, 2e3, 3e3);
  const Eigen::Vector3d air = v - AtmosphereRelativeVelocity_I_m_s(r, v);
  EXPECT_NEAR(air.dot(r), 0.0, 1e-6);
  EXPECT_EQ(air.z(), 0.0);
  EXPECT_NEAR(air.norm(), kEarthRotationRate_rad_s * std::hypot(r.x(), r.y()), 1e-9);
  // MakeAeroFlow expresses it in body axes.
  const Eigen::Matrix3d R_BI = R3(0.7) * R1(-0.3);
  const AeroFlow flow = MakeAeroFlow(r, v, R_BI, kRho_kg_m3);
  EXPECT_LT((flow.v_rel_B_m_s - R_BI * AtmosphereRelativeVelocity_I_m_s(r, v)).norm(), 1e-12);
  EXPECT_EQ(flow.density_kg_m3, kRho_kg_m3);
}

}  // namespace
}  // namespace magsim
