#pragma once
/// Exit criteria of the momentum-bias acquisition sequence detumble → wheel spin-up → nadir capture
/// (→ pointing), as instantaneous predicates plus one hold counter, so the mode sequencer can ask
/// "has this held for T seconds?" exactly like its rate exit (control/mode_sequencer.hpp: a
/// condition must hold at every sample j0 … j and (j − j0)·T_s ≥ hold; a failing sample resets j0).
///
///   detumble done   |w_BI_B| < detumbled_rate_rad_s, held for detumbled_hold_s. Inertial rate,
///                   because B-dot damps w_BI (the body then turns about once per orbit or slower).
///   spin-up done    |h_w − h_b| ≤ wheel_tolerance_fraction · |h_b|, held for wheel_hold_s.
///   capture done    the angle between z_B and nadir z_O ≤ capture_pointing_rad AND
///                   |w_BO_B| < capture_rate_rad_s, both held for capture_hold_s. Only the nadir
///                   axis is required: with a momentum bias yaw is corrected at the slow precession
///                   rate (momentum_bias.hpp) and may still be large when the z axis is captured.
/// Defaults: the values the lead's configs start from, each with its range in the field comment.
/// Pure functions and a counter of integer samples: never throw after Validate, never allocate.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace magsim {

struct AcquisitionExitConfig {
  double detumbled_rate_rad_s{0.005};    ///< 0.29 °/s [rad/s], in (0, 0.5]
  double detumbled_hold_s{600.0};        ///< [s], in [0, 1e5]
  double wheel_tolerance_fraction{0.05};  ///< [-], in (0, 0.5]
  double wheel_hold_s{60.0};             ///< [s], in [0, 1e5]
  double capture_pointing_rad{0.0873};   ///< 5° [rad], in (0, π]
  double capture_rate_rad_s{0.001};      ///< 0.057 °/s [rad/s], in (0, 0.5]
  double capture_hold_s{600.0};          ///< [s], in [0, 1e5]
  void Validate() const;
};

bool DetumbleCondition(const AcquisitionExitConfig& config, const Eigen::Vector3d& w_BI_B_rad_s);
bool SpinUpCondition(const AcquisitionExitConfig& config, double wheel_momentum_Nms, double bias_momentum_Nms);
bool CaptureCondition(const AcquisitionExitConfig& config, const Eigen::Quaterniond& q_OB,
                      const Eigen::Vector3d& w_BO_B_rad_s);

/// Angle between the body axis axis_B (nonzero) and the same axis of the reference, for q_RB
/// (B → R): atan2(|a × R_RB a|, a · R_RB a) in [0, π] [rad] (accurate at small and large angles).
double AxisPointingError_rad(const Eigen::Quaterniond& q_RB, const Eigen::Vector3d& axis_B);

/// "Held for hold_s": counts consecutive samples at which the condition is true.
class HoldCounter {
 public:
  /// hold_s ≥ 0 and sample_period_s > 0; the hold is rounded to whole samples (llround), as the
  /// sequencer's loader requires it to be a multiple of the period.
  HoldCounter(double hold_s, double sample_period_s);
  /// Feed sample j (in order): true from the first sample j with the condition true at j0 … j and
  /// j − j0 ≥ hold samples. A false sample resets.
  bool Update(bool condition);
  void Reset() { first_true_ = -1; sample_ = 0; }

 private:
  long long hold_samples_;
  long long sample_{0};        ///< index of the next sample
  long long first_true_{-1};   ///< j0, −1 when the last sample was false
};

}  // namespace magsim
