// The two momentum-bias stages (spin_up_law.hpp, momentum_bias_law.hpp) against what they wrap.
// Truth sources:
//  - the spin-up torque by hand from its closed form clamp(k_s (h_w − h_b), ±τ_max) (ramp and linear
//    region), and the B-dot part against a BdotLaw fed the same readings (the same law, an invariant);
//  - the pointing demand by hand from T_x = −d ω_x − σ h e_z, T_y = −k_θ e_y − d_θ ω_y,
//    T_z = −d ω_z + σ h e_x with e = 2 q_OB,vec, q_OB built independently of core/attitude.hpp as the
//    product of active rotations Rz(ψ) Ry(θ) Rx(φ) (R_OB = R_BOᵀ for R_BO = R1(φ) R2(θ) R3(ψ)).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "control/laws/bdot_law.hpp"
#include "control/laws/momentum_bias_law.hpp"
#include "control/laws/spin_up_law.hpp"
#include "core/input_error.hpp"

namespace magsim {
namespace {

TEST(SpinUpLaw, WheelTorqueIsTheClampedProportionalLawAndTheRodsFlyBdot) {
  WheelSpinUpConfig c;
  c.bias_momentum_Nms = -0.1;
  c.gain_1_s = 0.01;
  c.max_torque_Nm = 2e-4;
  const BdotParameters bdot{BdotVariant::kClassic, 1e4, 1.0};
  RodSet rods;
  rods.max_dipole_Am2 = Eigen::Vector3d::Constant(10.0);
  SpinUpLaw law(c, bdot, rods);
  BdotLaw reference(bdot, rods);
  Measurement m;
  const double h_w[] = {0.0, -0.05, -0.09, -0.1, -0.12};
  // k_s (h_w − h_b) = 1e-3, 5e-4, 1e-4, 0, −2e-4: the first two clamp at τ_max = 2e-4 N·m.
  const double expected_Nm[] = {2e-4, 2e-4, 1e-4, 0.0, -2e-4};
  for (int k = 0; k < 5; ++k) {
    m.wheel_momentum_Nms = h_w[k];
    m.b_meas_B_T = Eigen::Vector3d(2e-5 + 1e-7 * k, -1e-5 * k, 3e-5);
    const LawOutput out = law.Sample(m, Eigen::Vector3d::Zero(), k);
    const LawOutput ref = reference.Sample(m, Eigen::Vector3d::Zero(), k);
    EXPECT_EQ(out.T_c_B_Nm.x(), 0.0);
    EXPECT_EQ(out.T_c_B_Nm.z(), 0.0);
    EXPECT_NEAR(out.T_c_B_Nm.y(), expected_Nm[k], 1e-18) << k;
    EXPECT_TRUE(out.has_direct_dipole);
    EXPECT_EQ(out.m_direct_B_Am2, ref.m_direct_B_Am2) << k;
  }
  // Restart starts the reading history again: the first sample commands no dipole.
  law.Restart(m);
  EXPECT_EQ(law.Sample(m, Eigen::Vector3d::Zero(), 5.0).m_direct_B_Am2, Eigen::Vector3d::Zero());
  c.max_torque_Nm = 0.0;
  EXPECT_THROW(SpinUpLaw(c, bdot, rods), InputError);
}

TEST(MomentumBiasLaw, DemandIsTheClosedFormOfTheEstimatedErrorAndRates) {
  MomentumBiasPointingConfig c;
  c.bias_momentum_Nms = -0.5;
  c.precession_rate_1_s = 2e-3;
  c.nutation_damping_Nms_rad = 0.05;
  c.pitch_stiffness_Nm_rad = 3e-3;
  c.pitch_damping_Nms_rad = 0.2;
  MomentumBiasLaw law(c);
  Measurement m;
  const double roll = 0.03, pitch = -0.02, yaw = 0.4;  // a large yaw: e is 2 q_vec, not the angles
  m.attitude_est_rad = Eigen::Vector3d(roll, pitch, yaw);
  m.w_BO_B_rad_s = Eigen::Vector3d(1e-3, -2e-3, 5e-4);
  const Eigen::Quaterniond q_OB = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d e = 2.0 * q_OB.vec();  // q_OB.w() > 0 here
  const double h = 0.5, sigma_h = 2e-3 * h;
  const Eigen::Vector3d& w = m.w_BO_B_rad_s;
  const Eigen::Vector3d expected(-0.05 * w.x() - sigma_h * e.z(), -3e-3 * e.y() - 0.2 * w.y(), -0.05 * w.z() + sigma_h * e.x());
  const LawOutput out = law.Sample(m, Eigen::Vector3d(0.1, 0.2, 0.3), 0.0);  // commands are not followed
  EXPECT_LE((out.T_c_B_Nm - expected).norm(), 1e-15 * expected.norm());
  EXPECT_FALSE(out.has_direct_dipole);
  EXPECT_LE((law.last().error_rad - e).norm(), 1e-15);
  EXPECT_LE(std::abs(EstimatedQ_OB(m).angularDistance(q_OB)), 1e-15);
  c.bias_momentum_Nms = 0.5;  // a positive bias destabilises (momentum_bias.hpp)
  EXPECT_THROW(MomentumBiasLaw{c}, InputError);
}

}  // namespace
}  // namespace magsim
