#pragma once
/// The large-angle quaternion-feedback law (quaternion_pd.hpp, Wie §7.3) as a loop stage: from the
/// flight software's estimate to the torque demand
///   T_c = −K q_e,vec − C ω_e  [+ gyroscopic compensation],   q_e = q_RB = q_IR⁻¹ ⊗ q_IB,est
/// with the reference R of section `quaternion_pd` (attitude_targets.hpp):
///   orbital   R = O turned by the active command (3-2-1 angles of R relative to O): q_IR = q_IO ⊗ q_OR,
///             w_RI_R = R_RO w_OI_O; a zero command is nadir pointing;
///   inertial  q_IR fixed, w_RI_R = 0.
/// The orbital frame is what the flight software already holds: the estimate carries the 3-2-1
/// angles of B relative to O (so q_OB), and the estimated rate relative to O gives
/// w_OI_O = R_BO(angles)ᵀ (w_BI_B − w_BO_B) (sensors/measurement.hpp; the estimators compute both
/// from the orbit, which the flight software is assumed to know).
/// Stateless: Restart does nothing. Never throws after construction; finite for finite inputs.
#include <optional>

#include <Eigen/Core>

#include "control/laws/attitude_targets.hpp"
#include "control/laws/control_law.hpp"
#include "control/laws/quaternion_pd.hpp"
#include "control/laws/quaternion_pd_section.hpp"

namespace magsim {

class QuaternionAttitudeLaw final : public ControlLaw {
 public:
  /// Throws InputError for gains out of range or an unusable inertia (QuaternionPdLaw).
  QuaternionAttitudeLaw(const QuaternionPdSection& section, const Eigen::Matrix3d& inertia_kgm2);
  LawOutput Sample(const Measurement& measurement, const Eigen::Vector3d& command_rad, double time_s) override;
  void Restart(const Measurement& /*measurement*/) override {}
  /// The last sample's error (q_RB, ω_e, Φ) and its Lyapunov value (quaternion_pd.hpp).
  const QuaternionPdOutput& last() const { return last_; }
  const QuaternionPdLaw& law() const { return law_; }

 private:
  QuaternionPdLaw law_;
  PointingTarget target_;
  std::optional<InertialTarget> inertial_;
  std::optional<OrbitalTarget> orbital_;      ///< built for the command it was last asked for
  Eigen::Matrix3d R_RO_{Eigen::Matrix3d::Identity()};  ///< its offset, O → R [-]
  Eigen::Vector3d orbital_command_rad_{Eigen::Vector3d::Constant(std::nan(""))};
  QuaternionPdOutput last_;
};

}  // namespace magsim
