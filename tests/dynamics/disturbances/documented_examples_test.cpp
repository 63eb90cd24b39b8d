// The torque magnitudes docs/environment.md quotes for a 3U CubeSat and a 60 kg microsatellite at
// 500 km, computed through the library and checked against the box's closed forms: for a flow along
// x_B onto the A = d_y d_z face and a centre of mass δ ẑ off the geometric centre,
// |τ_aero| = ½ ρ V² C_D A δ; for sunlight along x_B on black faces, |τ_srp| = P A δ (P at 1 au).
// Densities: Vallado Table 8-4 and the Harris–Priester antapex/apex values at 500 km (the published
// tables); V the circular speed at 500 km (the co-rotating air changes it by at most ±6.6 %). The
// gravity-gradient maximum 3/2 n² |I_x − I_z| of the same homogeneous box gives the scale.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "dynamics/disturbances/aerodynamic_torque.hpp"
#include "dynamics/disturbances/srp_torque.hpp"
#include "environment/atmosphere.hpp"

namespace magsim {
namespace {

struct Spacecraft {
  const char* name;
  double mass_kg;
  Eigen::Vector3d dimensions_m;
  double offsets_m[2];  // centre-of-mass offsets along z_B shown in the docs
};

TEST(disturbances_documented_examples, CubeSatAndMicrosatelliteTorquesAt500KmMatchTheBoxClosedForms) {
  const double r_m = kWgs84SemiMajorAxis_m + 500e3;
  const double speed_m_s = std::sqrt(kEarthMu_m3_s2 / r_m);
  const double n2 = kEarthMu_m3_s2 / (r_m * r_m * r_m);
  const double P_N_m2 = SolarRadiationPressure_N_m2(kAstronomicalUnit_m);
  const HarrisPriesterColumns hp = HarrisPriesterColumnsAt(500e3);
  const struct {
    const char* label;
    double rho_kg_m3;
  } densities[] = {{"Table 8-4", ExponentialDensity_kg_m3(500e3)},
                   {"H-P night", hp.antapex_kg_m3},
                   {"H-P day", hp.apex_kg_m3}};
  EXPECT_NEAR(densities[0].rho_kg_m3, 6.967e-13, 1e-25);  // the published values at 500 km
  EXPECT_NEAR(densities[1].rho_kg_m3, 0.3916e-12, 1e-25);
  EXPECT_NEAR(densities[2].rho_kg_m3, 2.042e-12, 1e-24);
  std::printf("500 km: V = %.1f m/s, P = %.3e N/m^2\n", speed_m_s, P_N_m2);
  const Spacecraft craft[] = {{"3U CubeSat", 4.0, {0.1, 0.1, 0.34}, {0.02, 0.07}},
                              {"microsat", 60.0, {0.6, 0.6, 0.8}, {0.05, 0.10}}};
  SurfaceCoefficients coefficients;  // C_D = 2.2, black
  for (const Spacecraft& s : craft) {
    const Eigen::Vector3d& d = s.dimensions_m;
    const double face_m2 = d.y() * d.z();
    const double Ix = s.mass_kg * (d.y() * d.y() + d.z() * d.z()) / 12.0;
    const double Iz = s.mass_kg * (d.x() * d.x() + d.y() * d.y()) / 12.0;
    std::printf("%s %.2f x %.2f x %.2f m, %.0f kg: gravity gradient up to %.3e N m\n", s.name, d.x(), d.y(), d.z(),
                s.mass_kg, 1.5 * n2 * std::fabs(Ix - Iz));
    for (double offset_m : s.offsets_m) {
      const std::array<Facet, 6> box = BoxFacets(d, Eigen::Vector3d(0.0, 0.0, offset_m), coefficients);
      for (const auto& density : densities) {
        const SurfaceLoads aero =
            AerodynamicLoads_B(box, {speed_m_s * Eigen::Vector3d::UnitX(), density.rho_kg_m3});
        const double expected_Nm = 0.5 * density.rho_kg_m3 * speed_m_s * speed_m_s * 2.2 * face_m2 * offset_m;
        EXPECT_NEAR(aero.tau_B_Nm.norm(), expected_Nm, 1e-12 * expected_Nm);
        std::printf("  offset %.2f m, %-9s rho %.3e: aero %.3e N m\n", offset_m, density.label, density.rho_kg_m3,
                    aero.tau_B_Nm.norm());
      }
      const SurfaceLoads srp = SolarRadiationLoads_B(box, {Eigen::Vector3d::UnitX(), kAstronomicalUnit_m, 1.0});
      const double expected_srp_Nm = P_N_m2 * face_m2 * offset_m;
      EXPECT_NEAR(srp.tau_B_Nm.norm(), expected_srp_Nm, 1e-12 * expected_srp_Nm);
      std::printf("  offset %.2f m, SRP (black, 1 au): %.3e N m\n", offset_m, srp.tau_B_Nm.norm());
    }
  }
}

}  // namespace
}  // namespace magsim
