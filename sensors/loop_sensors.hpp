#pragma once
/// The sensing stage of a loop (ARCHITECTURE.md "per loop"): from the TRUE state at a control sample
/// to what the flight software knows (measurement.hpp). It reads the magnetometer (magnetometer.hpp),
/// estimates the attitude (attitude_knowledge.hpp) and picks the field the allocation uses: the
/// on-board model (given in I) rotated into body axes with the ESTIMATED attitude, or the
/// magnetometer reading. Which one is decided once, at construction.
///
/// Noise streams are named by sensor ("magnetometer", "attitude") and seeded from the run seed only,
/// so every loop with the same sensors sees the same noise sequence (common random numbers: the
/// loops' differences are then the field source's, not the draws'), and each sensor's noise is
/// independent of the other's. Never throws.
#include <cstdint>

#include <Eigen/Core>

#include "sensors/attitude_knowledge.hpp"
#include "sensors/magnetometer.hpp"
#include "sensors/measurement.hpp"
#include "core/random_stream.hpp"

namespace magsim {

struct SensorsConfig {                     // section `sensors`
  MagnetometerConfig magnetometer;
  AttitudeKnowledgeConfig attitude;
};

/// The truth a sensing stage reads at one control sample (all references valid during the call).
struct SensorInputs {
  const Eigen::Vector3d& attitude_rad;     ///< true roll, pitch, yaw of B relative to O [rad]
  const Eigen::Matrix3d& R_BI;             ///< true inertial → body [-]
  const Eigen::Matrix3d& R_OI;             ///< inertial → orbital [-]
  const Eigen::Vector3d& w_BI_B_rad_s;     ///< true body rate [rad/s]
  const Eigen::Vector3d& B_true_B_T;       ///< true field in body axes [T]
  const Eigen::Vector3d* B_model_I_T;      ///< the loop's on-board model field in I [T]; null: none
  const Eigen::Vector3d& m_rods_on_B_Am2;  ///< the rods' dipole if on at this instant, else 0 [A·m²]
};

class LoopSensors {
 public:
  /// field_from_magnetometer: the allocation uses the reading instead of the model.
  LoopSensors(const SensorsConfig& config, bool field_from_magnetometer, std::uint64_t run_seed);
  /// Updates the loop's held measurement in place (the step loop's hot path: no 21-double copy per
  /// sample). B_used_B_T is left as it is (NaN, as the loop initialises it) when the loop has neither
  /// a model nor a magnetometer field (the ideal loop).
  void Sample(const SensorInputs& in, Measurement& measurement);

 private:
  Magnetometer magnetometer_;
  AttitudeKnowledge attitude_;
  RandomStream magnetometer_noise_;
  RandomStream attitude_noise_;
  bool field_from_magnetometer_;
  bool attitude_ideal_;
  bool magnetometer_ideal_;
};

// Defined here: it runs for every loop at every control sample, and inlining it into the step loop
// keeps BM_PaperManeuver where it was before the stages were split out.
inline void LoopSensors::Sample(const SensorInputs& in, Measurement& m) {
  if (attitude_ideal_) {
    m.attitude_est_rad = in.attitude_rad;
    m.R_BI_est = in.R_BI;
  } else {
    const AttitudeEstimate est = attitude_.Estimate(in.attitude_rad, in.R_OI, in.R_BI, attitude_noise_);
    m.attitude_est_rad = est.angles_rad;
    m.R_BI_est = est.R_BI;
  }
  m.w_BI_B_rad_s = in.w_BI_B_rad_s;
  m.b_meas_B_T = magnetometer_ideal_ ? in.B_true_B_T
                                     : magnetometer_.Read(in.B_true_B_T, in.m_rods_on_B_Am2, magnetometer_noise_);
  if (field_from_magnetometer_) {
    m.B_used_B_T = m.b_meas_B_T;
  } else if (in.B_model_I_T) {
    m.B_used_B_T = m.R_BI_est * *in.B_model_I_T;
  }
}

}  // namespace magsim
