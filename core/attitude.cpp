#include "attitude.hpp"

#include <algorithm>
#include <cmath>

#include "core/elementary_rotations.hpp"

namespace magsim {
namespace {

// Below this |cos θ| the yaw/roll atan2 arguments are pure round-off (a rotation matrix built in
// double precision has element errors ~1e-16, so 1e-12 leaves a wide margin).
constexpr double kGimbalLockCosPitch = 1e-12;

}  // namespace

Eigen::Matrix3d R_BO_Nonlinear(const EulerAngles321& a) {
  return R1(a.roll_rad) * R2(a.pitch_rad) * R3(a.yaw_rad);
}

Eigen::Matrix3d R_BO_Linearized(const EulerAngles321& a) {
  const double phi = a.roll_rad, theta = a.pitch_rad, psi = a.yaw_rad;
  return (Eigen::Matrix3d() << 1.0, psi, -theta,  //
          -psi, 1.0, phi,                         //
          theta, -phi, 1.0)
      .finished();
}

Eigen::Matrix3d R_BO_PaperPrintedNonlinear(const EulerAngles321& a) {
  // Typed from Eq. 21 term by term (not as a transpose) so the test "printed == R_BOᵀ" checks the paper.
  const double cf = std::cos(a.roll_rad), sf = std::sin(a.roll_rad);
  const double ct = std::cos(a.pitch_rad), st = std::sin(a.pitch_rad);
  const double cp = std::cos(a.yaw_rad), sp = std::sin(a.yaw_rad);
  return (Eigen::Matrix3d() << cp * ct, cp * st * sf - sp * cf, cp * cf * st + sp * sf,  //
          sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,                      //
          -st, ct * sf, ct * cf)
      .finished();
}

Eigen::Matrix3d R_BO_PaperPrintedLinearized(const EulerAngles321& a) {
  const double phi = a.roll_rad, theta = a.pitch_rad, psi = a.yaw_rad;
  return (Eigen::Matrix3d() << 1.0, -psi, theta,  //
          psi, 1.0, -phi,                         //
          -theta, phi, 1.0)
      .finished();
}

EulerAngles321 Euler321From_R_BO(const Eigen::Matrix3d& R) {
  // R_BO = [[cθcψ, cθsψ, −sθ], [·, ·, sφcθ], [·, ·, cφcθ]].
  EulerAngles321 a;
  a.pitch_rad = -std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  // |cos θ|² compared with the squared bound: std::hypot's overflow care is not needed for the
  // elements of a rotation matrix, and it cost 4 % of a closed-loop run.
  if (R(0, 0) * R(0, 0) + R(0, 1) * R(0, 1) < kGimbalLockCosPitch * kGimbalLockCosPitch) {
    // cθ ≈ 0: the atan2 pairs below are both (0, 0). Put the whole rotation about z into roll
    // (ψ = 0); then row 1 of R_BO reduces to [sθ sφ, cφ, 0] with sθ = −R(0,2).
    a.yaw_rad = 0.0;
    a.roll_rad = std::atan2(-R(0, 2) * R(1, 0), R(1, 1));
    return a;
  }
  a.roll_rad = std::atan2(R(1, 2), R(2, 2));
  a.yaw_rad = std::atan2(R(0, 1), R(0, 0));
  return a;
}

}  // namespace magsim
