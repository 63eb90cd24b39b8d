// Truth sources:
//  - cross_product: the vector identity (a × b) × b = b (a·b) − a |b|², which gives the unloading
//    torque m_u × b = −k_u (Δh − b̂(b̂·Δh)); checked over 10⁴ random fields (fixed seed) for the sign
//    (the y torque opposes h_w − h*), the magnitude k_u |Δh| (1 − b̂_y²), and m_u,y = 0 exactly.
//  - holding torque: closed forms derived by hand from Euler's equation and the first-order
//    gravity-gradient torque with w_BI_B = R_BO (0, −n, 0) (control/laws/unloading_lever.hpp): zero at
//    nadir; roll φ: φ(4n²(I_y − I_z) − n h_w); pitch θ: 3n²(I_x − I_z) θ; yaw ψ: −ψ n (h_w − n(I_y − I_x)).
//  - pitch lever and offset against a hand computation: 500 km circular, a = 6 878 137 m,
//    n = sqrt(μ/a³) = 1.10678344633e-3 rad/s, I = diag(30, 40, 20) kg·m² → L = 3n²·10 =
//    3.67490879e-5 N·m/rad; k_u = 2e-4 /s and Δh = 1e-3 N·m·s → Δθ = 5.44231194e-3 rad; Δh = 0.05
//    N·m·s asks for 0.272 rad and is clipped to Δθ_max = 5° = 0.0872664626 rad.
//  - the premise of both (README "Flight modes"): dotting the torque balance m × b + τ_w ŷ = T_c
//    with b gives τ_w b_y = T_c·b for any exact allocation, so a dipole added after Eq. 24 changes the
//    body torque by m_u × b and the wheel torque not at all; checked over 10⁴ random fields;
//  - sign: with the offset held, the wheel torque changes by needs_y(Δθ) (unloading_lever.hpp), and
//    ḣ_w = −τ_w must equal −k_u Δh (the error decays).
#include "control/laws/unloading.hpp"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "control/allocation/allocator.hpp"
#include "control/laws/unloading_lever.hpp"
#include "core/constants.hpp"

namespace magsim {
namespace {

constexpr double kN_rad_s = 1.10678344633e-3;  // 500 km circular (hand value, see the top)
const Eigen::Matrix3d kInertia = Eigen::Vector3d(30.0, 40.0, 20.0).asDiagonal();

TEST(control_unloading, TorqueOpposesMomentumErrorPerpendicularToField) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> field(-50e-6, 50e-6), momentum(-2.0, 2.0);
  const UnloadingParameters p{UnloadingMethod::kCrossProduct, 1e-3, 0.5, 0.0};
  for (int trial = 0; trial < 10000; ++trial) {
    const Eigen::Vector3d b(field(rng), field(rng), field(rng));
    const double h_w = momentum(rng);
    const Eigen::Vector3d m = UnloadingDipole_B_Am2(p, h_w, b);
    EXPECT_EQ(m.y(), 0.0);
    const Eigen::Vector3d torque = m.cross(b);
    const Eigen::Vector3d dh(0.0, h_w - p.target_momentum_Nms, 0.0);
    const Eigen::Vector3d b_hat = b.normalized();
    const Eigen::Vector3d expected = -p.gain_per_s * (dh - b_hat * b_hat.dot(dh));
    EXPECT_LE((torque - expected).norm(), 1e-12 * p.gain_per_s * 2.5);
    const double by2 = b_hat.y() * b_hat.y();
    EXPECT_NEAR(torque.y(), -p.gain_per_s * dh.y() * (1.0 - by2), 1e-15);
  }
  EXPECT_EQ(UnloadingDipole_B_Am2(p, 3.0, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
}

TEST(control_unloading, AnAddedDipoleNeverReachesTheWheel) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> field(-50e-6, 50e-6), torque(-1e-3, 1e-3);
  const auto eq24 = MakeAllocator(AllocationConfig{}, {true, false, true});
  const UnloadingParameters p{UnloadingMethod::kCrossProduct, 1e-3, 0.0, 0.0};
  for (int trial = 0; trial < 10000; ++trial) {
    const Eigen::Vector3d b(field(rng), field(rng), field(rng));
    if (std::fabs(b.y()) < 0.05 * b.norm()) continue;  // away from Eq. 24's regularised band
    LawOutput law;
    law.T_c_B_Nm = Eigen::Vector3d(torque(rng), torque(rng), torque(rng));
    const AllocationResult plain = AllocateLawOutput(*eq24, law, b);
    law.m_direct_B_Am2 = UnloadingDipole_B_Am2(p, 0.3, b);
    law.has_direct_dipole = true;
    const AllocationResult with = AllocateLawOutput(*eq24, law, b);
    EXPECT_NEAR(with.tau_wheel_Nm * b.y(), law.T_c_B_Nm.dot(b), 1e-15);
    EXPECT_EQ(with.tau_wheel_Nm, plain.tau_wheel_Nm);
    const Eigen::Vector3d body_torque = with.m_B_Am2.cross(b) + Eigen::Vector3d(0.0, with.tau_wheel_Nm, 0.0);
    EXPECT_LE((body_torque - law.T_c_B_Nm - law.m_direct_B_Am2.cross(b)).norm(), 1e-15);
  }
}

TEST(control_unloading, HoldingTorqueMatchesTheSmallAngleClosedForms) {
  const double n = kN_rad_s, h_w = 0.15, a = 1e-4;  // a: small angle [rad]; second-order terms ~1e-4 relative
  EXPECT_LE(HoldingTorque_B_Nm(kInertia, n, Eigen::Vector3d::Zero(), h_w).norm(), 1e-20);
  const Eigen::Vector3d roll = HoldingTorque_B_Nm(kInertia, n, {a, 0.0, 0.0}, h_w);
  const double roll_expected = a * (4.0 * n * n * (40.0 - 20.0) - n * h_w);
  EXPECT_NEAR(roll.x(), roll_expected, 1e-3 * std::fabs(roll_expected));
  const Eigen::Vector3d pitch = HoldingTorque_B_Nm(kInertia, n, {0.0, a, 0.0}, h_w);
  EXPECT_NEAR(pitch.y(), 3.0 * n * n * (30.0 - 20.0) * a, 1e-3 * 3.0 * n * n * 10.0 * a);
  EXPECT_LE(std::hypot(pitch.x(), pitch.z()), 1e-20);  // a pure pitch needs only a pitch torque
  const Eigen::Vector3d yaw = HoldingTorque_B_Nm(kInertia, n, {0.0, 0.0, a}, h_w);
  const double yaw_expected = -a * n * (h_w - n * (40.0 - 30.0));
  EXPECT_NEAR(yaw.z(), yaw_expected, 1e-3 * std::fabs(yaw_expected));
}

TEST(control_unloading, PitchLeverAndOffsetMatchTheHandComputation) {
  const double lever = PitchUnloadingLever_Nm_rad(kInertia, kN_rad_s, Eigen::Vector3d::Zero());
  EXPECT_NEAR(lever, 3.67490879e-5, 1e-12);
  const UnloadingParameters p{UnloadingMethod::kPitchOffset, 2e-4, 0.1, 5.0 * kPi / 180.0};
  // Unclipped: Δθ = k_u Δh / L, and the pitch it holds changes the wheel torque by needs_y(Δθ), so
  // ḣ_w = −needs_y(Δθ) = −k_u Δh (to the lever's first-order accuracy).
  const double offset = PitchUnloadingOffset_rad(p, lever, 0.1 + 1e-3);
  EXPECT_NEAR(offset, 5.44231194e-3, 1e-10);  // 2e-8 relative: the lever's central difference
  const double hdot = -HoldingTorque_B_Nm(kInertia, kN_rad_s, {0.0, offset, 0.0}, 0.101).y();
  EXPECT_NEAR(hdot, -2e-4 * 1e-3, 1e-2 * 2e-7);
  EXPECT_NEAR(PitchUnloadingOffset_rad(p, lever, 0.1 - 1e-3), -5.44231194e-3, 1e-10);  // odd in Δh
  EXPECT_EQ(PitchUnloadingOffset_rad(p, lever, 0.15), p.max_offset_rad);  // clipped
  EXPECT_EQ(PitchUnloadingOffset_rad(p, lever, 0.05), -p.max_offset_rad);
  EXPECT_NEAR(p.max_offset_rad, 0.0872664626, 1e-10);
  EXPECT_EQ(PitchUnloadingOffset_rad(p, 0.0, 0.15), 0.0);  // no lever: no offset
  // I_x < I_z flips the lever's sign, and with it the offset: the error still decays.
  const Eigen::Matrix3d flipped = Eigen::Vector3d(20.0, 40.0, 30.0).asDiagonal();
  const double flipped_lever = PitchUnloadingLever_Nm_rad(flipped, kN_rad_s, Eigen::Vector3d::Zero());
  EXPECT_NEAR(flipped_lever, -3.67490879e-5, 1e-12);
  const double flipped_offset = PitchUnloadingOffset_rad(p, flipped_lever, 0.101);
  EXPECT_LT(flipped_offset, 0.0);
  EXPECT_LT(-HoldingTorque_B_Nm(flipped, kN_rad_s, {0.0, flipped_offset, 0.0}, 0.101).y(), 0.0);
}

TEST(control_unloading, StageFliesOneLawAndFollowsTheCommand) {
  const Eigen::Vector3d b(20e-6, 5e-6, -30e-6);
  WheelUnloading cross({UnloadingMethod::kCrossProduct, 1e-3, 0.0, 0.0}, kInertia, kN_rad_s);
  const UnloadingCommand c = cross.Sample(0.2, b, Eigen::Vector3d::Zero());
  EXPECT_TRUE(c.has_direct_dipole);
  EXPECT_FALSE(c.has_reference_offset);
  EXPECT_EQ(c.m_direct_B_Am2, UnloadingDipole_B_Am2({UnloadingMethod::kCrossProduct, 1e-3, 0.0, 0.0}, 0.2, b));
  const UnloadingParameters p{UnloadingMethod::kPitchOffset, 1e-4, 0.0, 0.5};
  WheelUnloading pitch(p, kInertia, kN_rad_s);
  const Eigen::Vector3d roll5(5.0 * kPi / 180.0, 0.0, 0.0);
  for (const Eigen::Vector3d& command : {Eigen::Vector3d::Zero().eval(), roll5, Eigen::Vector3d::Zero().eval()}) {
    const UnloadingCommand u = pitch.Sample(0.01, b, command);
    EXPECT_FALSE(u.has_direct_dipole);
    EXPECT_TRUE(u.has_reference_offset);
    EXPECT_EQ(u.m_direct_B_Am2, Eigen::Vector3d::Zero());
    EXPECT_EQ(u.reference_offset_rad.x(), 0.0);
    EXPECT_EQ(u.reference_offset_rad.z(), 0.0);
    const double lever = PitchUnloadingLever_Nm_rad(kInertia, kN_rad_s, command);
    EXPECT_EQ(u.reference_offset_rad.y(), PitchUnloadingOffset_rad(p, lever, 0.01));
  }
}

}  // namespace
}  // namespace magsim
