#pragma once
/// Exit predicates of the momentum-bias acquisition sequence detumble → wheel spin-up → nadir capture
/// (→ pointing), instantaneous: the mode sequencer (control/modes/mode_sequencer.hpp) asks them at
/// every control sample and holds them for the mode exit's `for_s` (true at every sample j0 … j and
/// (j − j0)·T_s ≥ hold; a failing sample resets), as it holds its rate exit, which ends detumbling.
///
///   spin-up done    |h_w − h_b| ≤ tolerance_fraction · |h_b| (exit `wheel_at_bias`).
///   capture done    the angle between z_B and nadir z_O ≤ pointing_rad AND |w_BO_B| < rate_below_rad_s
///                   (exit `nadir_captured`). Only the nadir axis is required: with a momentum bias
///                   yaw is corrected at the slow precession rate (momentum_bias.hpp) and may still
///                   be large when the z axis is captured.
/// The thresholds and their ranges are the mode exit's keys (docs/flight_modes.md). Pure functions:
/// never throw, never allocate.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace magsim {

bool SpinUpCondition(double tolerance_fraction, double wheel_momentum_Nms, double bias_momentum_Nms);
bool CaptureCondition(double pointing_rad, double rate_below_rad_s, const Eigen::Quaterniond& q_OB,
                      const Eigen::Vector3d& w_BO_B_rad_s);

/// Angle between the body axis axis_B (nonzero) and the same axis of the reference, for q_RB
/// (B → R): atan2(|a × R_RB a|, a · R_RB a) in [0, π] [rad] (accurate at small and large angles).
double AxisPointingError_rad(const Eigen::Quaterniond& q_RB, const Eigen::Vector3d& axis_B);

}  // namespace magsim
