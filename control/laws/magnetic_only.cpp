#include "magnetic_only.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "control/laws/config_checks.hpp"

namespace magsim {

Eigen::Vector3d ProjectPerpendicular(const Eigen::Vector3d& T_B_Nm, const Eigen::Vector3d& b_B_T) {
  const double b2 = b_B_T.squaredNorm();
  if (!(b2 > 0.0)) return Eigen::Vector3d::Zero();
  return T_B_Nm - b_B_T * (b_B_T.dot(T_B_Nm) / b2);
}

Eigen::Vector3d MagneticOnlyDipole_B_Am2(const Eigen::Vector3d& T_c_B_Nm, const Eigen::Vector3d& b_B_T) {
  const double b2 = b_B_T.squaredNorm();
  if (!(b2 > 0.0)) return Eigen::Vector3d::Zero();
  return b_B_T.cross(T_c_B_Nm) / b2;
}

void MagneticOnlyGainsConfig::Validate() const {
  CheckRangeOpenLow(epsilon, 0.0, 1.0, "epsilon", "(0, 1]");
  CheckRangeOpenLow(k_p_1_s2, 0.0, 10.0, "k_p_1_s2", "(0, 10]");
  CheckRangeOpenLow(k_v_1_s, 0.0, 10.0, "k_v_1_s", "(0, 10]");
}

QuaternionPdConfig MagneticOnlyGainsConfig::ToQuaternionPd() const {
  QuaternionPdConfig c;
  c.form = QuaternionGainForm::kInertiaScaled;
  c.k_1_s2 = epsilon * epsilon * k_p_1_s2;
  c.c_1_s = epsilon * k_v_1_s;
  c.gyroscopic_compensation = false;
  return c;
}

Eigen::Matrix3d AveragedFieldProjection(std::span<const Eigen::Vector3d> b_samples_T) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  std::size_t used = 0;
  for (const Eigen::Vector3d& b : b_samples_T) {
    const double b2 = b.squaredNorm();
    if (!(b2 > 0.0)) continue;
    sum += Eigen::Matrix3d::Identity() - b * b.transpose() / b2;
    ++used;
  }
  return used > 0 ? Eigen::Matrix3d(sum / static_cast<double>(used)) : Eigen::Matrix3d::Zero();
}

MagneticOnlyAveragedAnalysis AnalyseMagneticOnlyGains(const MagneticOnlyGainsConfig& gains,
                                                      const Eigen::Matrix3d& Gamma_av, double mean_motion_rad_s) {
  MagneticOnlyAveragedAnalysis a;
  // Γ_av is symmetric by construction; the self-adjoint solver returns its eigenvalues ascending.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (Gamma_av + Gamma_av.transpose()),
                                                           Eigen::EigenvaluesOnly);
  double max_wn = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double g = std::clamp(eig.eigenvalues()[i], 0.0, 1.0);
    a.gamma[i] = g;
    const double wn = gains.epsilon * std::sqrt(gains.k_p_1_s2 * g / 2.0);
    const double zeta = gains.k_v_1_s * std::sqrt(g / (2.0 * gains.k_p_1_s2));
    a.natural_frequency_rad_s[i] = wn;
    a.damping_ratio[i] = zeta;
    // s² + 2ζω_n s + ω_n² = 0: underdamped envelope ζω_n; overdamped, the slower real root
    // ω_n (ζ − √(ζ² − 1)), written without the cancellation.
    a.decay_rate_1_s[i] = zeta < 1.0 ? zeta * wn : wn / (zeta + std::sqrt(zeta * zeta - 1.0));
    max_wn = std::max(max_wn, wn);
  }
  a.bandwidth_to_orbit_rate = mean_motion_rad_s > 0.0 ? max_wn / mean_motion_rad_s : 0.0;
  a.gamma_positive_definite = a.gamma[0] > 1e-9;
  return a;
}

}  // namespace magsim
