// Closed-loop step response of DiscretePdController + RigidBodyPlant on one axis, with the controller
// torque applied directly (the paper's `ideal` loop) and no orbit: angles are 3-2-1 angles of B
// relative to I, so the orbital-rate coupling is absent and each axis is the double integrator
// I θ̈ = T. Gains: paper Section 4.5 (X set for roll; Y set for pitch and yaw).
// Truth sources (independent of the library's integrator and controller code):
//  * the exact sampled-data system: plant discretised under ZOH by a matrix exponential, the filter
//    by exp(−N Ts), iterated as a linear recursion;
//  * the continuous closed loop of C(s) = P [1 + D N s/(s + N)] and 1/(I s²), states (θ, ω, x),
//    solved by the matrix exponential of the augmented 4×4 system.
#include <array>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "control/laws/pd_controller.hpp"
#include "core/attitude.hpp"
#include "dynamics/rigid_body.hpp"
#include "tests/control/laws/paper_gains.hpp"

namespace magsim {
namespace {

constexpr double kStep_rad = 1e-3;       // small step command: the single-axis motion is linear
constexpr double kDuration_s = 6000.0;   // ≈ 3 time constants of the slow closed-loop pole (≈ 1/D)
const Eigen::Vector3d kPrincipalInertia_kgm2(30.0, 40.0, 20.0);  // paper Section 4.5

struct AxisCase {
  int axis;  // 0 = roll (x), 1 = pitch (y), 2 = yaw (z)
};
void PrintTo(const AxisCase& c, std::ostream* os) { *os << "axis " << c.axis; }

double AxisAngle(const EulerAngles321& a, int axis) {
  return axis == 0 ? a.roll_rad : axis == 1 ? a.pitch_rad : a.yaw_rad;
}

/// Runs the library loop and returns θ at every sample k·Ts, k = 0 … K.
std::vector<double> SimulateLibraryLoop(int axis, double Ts_s) {
  const RigidBodyPlant plant(kPrincipalInertia_kgm2.asDiagonal());
  const DiscretePdController pd(kPaperGains, Ts_s);
  const Eigen::Vector3d command_rad = Eigen::Vector3d::Unit(axis) * kStep_rad;
  RigidBodyState s;
  PdState x;
  const int samples = static_cast<int>(std::lround(kDuration_s / Ts_s));
  std::vector<double> theta;
  theta.reserve(static_cast<std::size_t>(samples) + 1);
  for (int k = 0; k <= samples; ++k) {
    // No orbit: "O" is I, so R_BO := R_BI = R_IBᵀ.
    const EulerAngles321 a = Euler321From_R_BO(s.q_IB.conjugate().toRotationMatrix());
    theta.push_back(AxisAngle(a, axis));
    const Eigen::Vector3d error_rad = command_rad - Eigen::Vector3d(a.roll_rad, a.pitch_rad, a.yaw_rad);
    const Eigen::Vector3d T_c_B_Nm = pd.Output(error_rad, x);
    x = pd.Update(error_rad, x);
    s = plant.Step(s, T_c_B_Nm, 0.0, Ts_s);
  }
  return theta;
}

class control_pd_step_response : public ::testing::TestWithParam<AxisCase> {};

TEST_P(control_pd_step_response, MatchesExactSampledDataSystem) {
  const int axis = GetParam().axis;
  const double I = kPrincipalInertia_kgm2[axis];
  const PdGains g = kPaperGains[static_cast<std::size_t>(axis)];
  constexpr double kTs_s = 0.1;

  // ZOH plant: exp([[0, 1, 0], [0, 0, 1/I], [0, 0, 0]] Ts) = [[Φ, Γ], [0, 1]].
  Eigen::Matrix3d plant_aug = Eigen::Matrix3d::Zero();
  plant_aug(0, 1) = 1.0;
  plant_aug(1, 2) = 1.0 / I;
  const Eigen::Matrix3d plant_exp = (plant_aug * kTs_s).exp();
  const Eigen::Matrix2d Phi = plant_exp.topLeftCorner<2, 2>();
  const Eigen::Vector2d Gamma = plant_exp.topRightCorner<2, 1>();
  const double decay = std::exp(-g.N_rad_s * kTs_s);

  const std::vector<double> theta = SimulateLibraryLoop(axis, kTs_s);
  Eigen::Vector2d z = Eigen::Vector2d::Zero();  // (θ, ω)
  double filter = 0.0;
  // The library integrates the nonlinear quaternion kinematics with RK4; on a fixed axis RK4 is
  // exact for the rate and O((ω Ts)⁵) for the angle, ω ≤ 1e-4 rad/s, so agreement is at round-off
  // (~1e-16 rad). 1e-6 of the step (1e-9 rad) is far below the brief's 1 % and still catches any
  // error in the law, the ZOH or the filter discretisation.
  constexpr double kTolFractionOfStep = 1e-6;
  double worst = 0.0;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    worst = std::max(worst, std::fabs(theta[k] - z(0)));
    const double e = kStep_rad - z(0);
    const double u = g.P * (e + g.D_s * g.N_rad_s * (e - filter));
    filter = e + (filter - e) * decay;
    z = Phi * z + Gamma * u;
  }
  EXPECT_LT(worst, kTolFractionOfStep * kStep_rad);
  // The loop settles toward the command (type-2 plant, no steady-state error).
  EXPECT_NEAR(theta.back(), kStep_rad, 0.2 * kStep_rad);
}

TEST_P(control_pd_step_response, MatchesContinuousTransferFunctionAtSmallSamplePeriod) {
  const int axis = GetParam().axis;
  const double I = kPrincipalInertia_kgm2[axis];
  const PdGains g = kPaperGains[static_cast<std::size_t>(axis)];
  // Sampling the derivative path holds its output for Ts, adding ≈ N Ts / 2 of the derivative kick's
  // impulse P·D·e0, so the sampled loop departs from the continuous one by O(Ts): measured 0.2 % of
  // the step at Ts = 0.01 s (and 2 % at Ts = 0.1 s). Tolerance: the brief's 1 % of the step.
  constexpr double kTs_s = 0.01;
  constexpr double kTolFractionOfStep = 0.01;

  const double PDN = g.P * g.D_s * g.N_rad_s;
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();  // states (θ, ω, x, r)
  M(0, 1) = 1.0;
  M(1, 0) = -(g.P + PDN) / I;
  M(1, 2) = -PDN / I;
  M(1, 3) = (g.P + PDN) / I;
  M(2, 0) = -g.N_rad_s;
  M(2, 2) = -g.N_rad_s;
  M(2, 3) = g.N_rad_s;
  const Eigen::Vector4d z0(0.0, 0.0, 0.0, kStep_rad);

  const std::vector<double> theta = SimulateLibraryLoop(axis, kTs_s);
  double worst = 0.0;
  // Compare every 10 s (the response has no features faster than the 1 s filter, which only acts
  // through the kick impulse).
  const std::size_t stride = static_cast<std::size_t>(std::lround(10.0 / kTs_s));
  for (std::size_t k = 0; k < theta.size(); k += stride) {
    const double t_s = static_cast<double>(k) * kTs_s;
    const double theta_ref = ((M * t_s).exp() * z0)(0);
    worst = std::max(worst, std::fabs(theta[k] - theta_ref));
  }
  EXPECT_LT(worst, kTolFractionOfStep * kStep_rad);
}

INSTANTIATE_TEST_SUITE_P(Axes, control_pd_step_response, ::testing::Values(AxisCase{0}, AxisCase{1}, AxisCase{2}),
                         [](const ::testing::TestParamInfo<AxisCase>& info) {
                           return std::string(info.param.axis == 0 ? "Roll" : info.param.axis == 1 ? "Pitch" : "Yaw");
                         });

}  // namespace
}  // namespace magsim
