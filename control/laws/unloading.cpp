#include "unloading.hpp"

#include <algorithm>
#include <cmath>

#include "control/laws/unloading_lever.hpp"

namespace magsim {

Eigen::Vector3d UnloadingDipole_B_Am2(const UnloadingParameters& p, double h_w, const Eigen::Vector3d& b) {
  const double b2 = b.squaredNorm();
  if (!(b2 > 0.0)) return Eigen::Vector3d::Zero();
  const double dh = h_w - p.target_momentum_Nms;
  // (Δh ŷ) × b written out: the y component is exactly 0.
  return (p.gain_per_s * dh / b2) * Eigen::Vector3d(b.z(), 0.0, -b.x());
}

double PitchUnloadingOffset_rad(const UnloadingParameters& p, double lever_Nm_rad, double h_w) {
  if (!(std::fabs(lever_Nm_rad) >= 1e-12)) return 0.0;
  const double offset_rad = p.gain_per_s * (h_w - p.target_momentum_Nms) / lever_Nm_rad;
  return std::clamp(offset_rad, -p.max_offset_rad, p.max_offset_rad);
}

WheelUnloading::WheelUnloading(const UnloadingParameters& params, const Eigen::Matrix3d& inertia_kgm2,
                               double mean_motion_rad_s)
    : params_(params),
      inertia_kgm2_(inertia_kgm2),
      mean_motion_rad_s_(mean_motion_rad_s),
      lever_command_rad_(Eigen::Vector3d::Zero()),
      lever_Nm_rad_(params.method == UnloadingMethod::kPitchOffset
                        ? PitchUnloadingLever_Nm_rad(inertia_kgm2, mean_motion_rad_s, Eigen::Vector3d::Zero())
                        : 0.0) {}

UnloadingCommand WheelUnloading::Sample(double h_w, const Eigen::Vector3d& b_B_T, const Eigen::Vector3d& command_rad) {
  UnloadingCommand out;
  if (params_.method == UnloadingMethod::kCrossProduct) {
    out.m_direct_B_Am2 = UnloadingDipole_B_Am2(params_, h_w, b_B_T);
    out.has_direct_dipole = true;
    return out;
  }
  if (command_rad != lever_command_rad_) {  // commands change rarely: the lever is recomputed only then
    lever_command_rad_ = command_rad;
    lever_Nm_rad_ = PitchUnloadingLever_Nm_rad(inertia_kgm2_, mean_motion_rad_s_, command_rad);
  }
  out.reference_offset_rad.y() = PitchUnloadingOffset_rad(params_, lever_Nm_rad_, h_w);
  out.has_reference_offset = true;
  return out;
}

}  // namespace magsim
