#include "momentum_bias.hpp"

#include <algorithm>
#include <cmath>

#include "control/laws/config_checks.hpp"

namespace magsim {
namespace {

void CheckBias(double bias_momentum_Nms) {
  CheckRange(bias_momentum_Nms, -100.0, -1e-6, "bias_momentum_Nms",
             "[−100, −1e-6] (negative: along −y_B, the orbit normal of a nadir pointer)");
}

// The coefficients of the linear roll/yaw model of the header (h = −h_w).
struct RollYawCoefficients {
  double g;      ///< gyroscopic coupling [N·m·s]
  double k_phi;  ///< roll stiffness [N·m/rad]
  double k_psi;  ///< yaw stiffness [N·m/rad]
};

RollYawCoefficients Coefficients(const Eigen::Vector3d& I, double n, double h_w, bool gravity_gradient) {
  const double h = -h_w;
  RollYawCoefficients c;
  c.g = h + n * (I.y() - I.x() - I.z());
  c.k_phi = n * (h + n * (I.y() - I.z())) + (gravity_gradient ? 3.0 * n * n * (I.y() - I.z()) : 0.0);
  c.k_psi = n * (h + n * (I.y() - I.x()));
  return c;
}

}  // namespace

void WheelSpinUpConfig::Validate() const {
  CheckBias(bias_momentum_Nms);
  CheckRangeOpenLow(gain_1_s, 0.0, 10.0, "gain_1_s", "(0, 10]");
  CheckRangeOpenLow(max_torque_Nm, 0.0, 10.0, "max_torque_Nm", "(0, 10]");
}

double SpinUpWheelTorque_Nm(const WheelSpinUpConfig& c, double wheel_momentum_Nms) {
  return std::clamp(c.gain_1_s * (wheel_momentum_Nms - c.bias_momentum_Nms), -c.max_torque_Nm, c.max_torque_Nm);
}

void MomentumBiasPointingConfig::Validate() const {
  CheckBias(bias_momentum_Nms);
  CheckRange(precession_rate_1_s, 0.0, 0.1, "precession_rate_1_s", "[0, 0.1]");
  CheckRange(nutation_damping_Nms_rad, 0.0, 100.0, "nutation_damping_Nms_rad", "[0, 100]");
  CheckRangeOpenLow(pitch_stiffness_Nm_rad, 0.0, 10.0, "pitch_stiffness_Nm_rad", "(0, 10]");
  CheckRangeOpenLow(pitch_damping_Nms_rad, 0.0, 100.0, "pitch_damping_Nms_rad", "(0, 100]");
}

MomentumBiasOutput MomentumBiasPointing(const MomentumBiasPointingConfig& c, const MomentumBiasInput& in) {
  MomentumBiasOutput out;
  const Eigen::Quaterniond& q = in.q_OB;
  const double sign = q.w() < 0.0 ? -1.0 : 1.0;  // the shorter rotation
  out.error_rad = 2.0 * sign * q.vec();
  const Eigen::Vector3d& e = out.error_rad;
  const Eigen::Vector3d& w = in.w_BO_B_rad_s;
  const double h = -c.bias_momentum_Nms;
  const double sigma_h = c.precession_rate_1_s * h;
  const double d = c.nutation_damping_Nms_rad;
  out.T_c_B_Nm = Eigen::Vector3d(-d * w.x() - sigma_h * e.z(),
                                 -c.pitch_stiffness_Nm_rad * e.y() - c.pitch_damping_Nms_rad * w.y(),
                                 -d * w.z() + sigma_h * e.x());
  return out;
}

double NutationFrequency_rad_s(double bias_momentum_Nms, double I_x_kgm2, double I_z_kgm2) {
  return std::fabs(bias_momentum_Nms) / std::sqrt(I_x_kgm2 * I_z_kgm2);
}

MomentumBiasRates MomentumBiasDesignRates(const MomentumBiasPointingConfig& c, const Eigen::Vector3d& I) {
  MomentumBiasRates r;
  r.precession_decay_1_s = c.precession_rate_1_s;
  r.nutation_decay_1_s = c.nutation_damping_Nms_rad * (I.x() + I.z()) / (2.0 * I.x() * I.z()) - c.precession_rate_1_s;
  r.nutation_rad_s = NutationFrequency_rad_s(c.bias_momentum_Nms, I.x(), I.z());
  return r;
}

RollYawModes RollYawFrequencies(const Eigen::Vector3d& I, double n, double h_w, bool gravity_gradient) {
  const RollYawCoefficients k = Coefficients(I, n, h_w, gravity_gradient);
  // a x² − b x + c = 0 in x = ω².
  const double a = I.x() * I.z();
  const double b = I.x() * k.k_psi + I.z() * k.k_phi + k.g * k.g;
  const double c = k.k_phi * k.k_psi;
  const double disc = b * b - 4.0 * a * c;
  RollYawModes modes;
  if (!(disc >= 0.0 && b > 0.0 && c >= 0.0)) return modes;
  const double root = std::sqrt(disc);
  const double x_fast = (b + root) / (2.0 * a);
  const double x_slow = 2.0 * c / (b + root);  // the other root without the cancellation of b − root
  modes.nutation_rad_s = std::sqrt(x_fast);
  modes.orbital_rad_s = std::sqrt(x_slow);
  modes.oscillatory = true;
  return modes;
}

Eigen::Matrix4d RollYawClosedLoopMatrix(const Eigen::Vector3d& I, double n, double h_w, bool gravity_gradient,
                                        const MomentumBiasPointingConfig& c) {
  const RollYawCoefficients k = Coefficients(I, n, h_w, gravity_gradient);
  const double sigma_h = c.precession_rate_1_s * (-c.bias_momentum_Nms);
  const double d = c.nutation_damping_Nms_rad;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 2) = 1.0;
  A(1, 3) = 1.0;
  // I_x φ̈ = −k_φ φ − σh ψ − d φ̇ − g ψ̇
  A(2, 0) = -k.k_phi / I.x();
  A(2, 1) = -sigma_h / I.x();
  A(2, 2) = -d / I.x();
  A(2, 3) = -k.g / I.x();
  // I_z ψ̈ = σh φ − k_ψ ψ + g φ̇ − d ψ̇
  A(3, 0) = sigma_h / I.z();
  A(3, 1) = -k.k_psi / I.z();
  A(3, 2) = k.g / I.z();
  A(3, 3) = -d / I.z();
  return A;
}

}  // namespace magsim
