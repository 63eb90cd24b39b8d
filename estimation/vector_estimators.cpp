#include "vector_estimators.hpp"

#include <algorithm>
#include <cmath>

#include "core/attitude.hpp"
#include "core/rotation_vector.hpp"
#include "estimation/quest.hpp"
#include "estimation/triad.hpp"
#include "sensors/gyro.hpp"

namespace magsim {

void WriteAttitudeEstimate(const TruthSample& truth, const Eigen::Quaterniond& q_IB, const Eigen::Vector3d& w_BI_B,
                           Measurement& m) {
  m.R_BI_est = q_IB.conjugate().toRotationMatrix();
  const Eigen::Matrix3d R_BO_est = m.R_BI_est * truth.R_OI.transpose();
  const EulerAngles321 a = Euler321From_R_BO(R_BO_est);
  m.attitude_est_rad = Eigen::Vector3d(a.roll_rad, a.pitch_rad, a.yaw_rad);
  m.w_BI_B_rad_s = w_BI_B;
  m.w_BO_B_rad_s = w_BI_B - R_BO_est * truth.w_OI_O_rad_s;
}

ObservationSet::ObservationSet(const EstimatorContext& c)
    : B_reference_I_(c.B_reference_I_T), sun_I_(c.sun_I), sigma_sun_(c.config.attitude.sun_sensor_sigma_rad) {
  const AttitudeKnowledgeConfig& a = c.config.attitude;
  model_sigma_ = c.reference_is_truth ? 0.0 : a.model_error_sigma_rad;
  noise_T_ = a.magnetometer_sigma_from_noise ? c.config.magnetometer.noise_T : 0.0;
  sigma_magnetometer_ = std::hypot(a.magnetometer_sigma_rad, model_sigma_);
  // TRIAD follows the sun sensor when it is the more accurate (with from_noise: a typical 30 µT field).
  sun_first_ = sigma_sun_ < (noise_T_ > 0.0 ? std::hypot(noise_T_ / 30e-6, model_sigma_) : sigma_magnetometer_);
}

int ObservationSet::Collect(const Measurement& m) {
  Eigen::Vector3d b, r;
  double sigma = sigma_magnetometer_;
  if (noise_T_ > 0.0) {  // capped at the observation's range (π/2) for a reading near zero
    const double b_T = m.b_meas_B_T.norm();
    sigma = b_T > 0.0 ? std::min(std::hypot(noise_T_ / b_T, model_sigma_), 1.5) : 1.5;
  }
  items_[0] = {m.b_meas_B_T, *B_reference_I_, sigma};
  has_magnetometer_ = NormalisedVectors(items_[0], b, r);
  has_sun_ = false;
  if (sun_I_ && m.sun_valid && m.sun_new) {
    items_[1] = {m.sun_B, *sun_I_, sigma_sun_};
    has_sun_ = NormalisedVectors(items_[1], b, r);
  }
  return static_cast<int>(has_magnetometer_) + static_cast<int>(has_sun_);
}

SnapshotEstimator::SnapshotEstimator(const EstimatorContext& c, Method method)
    : observations_(c), method_(method), dt_s_(c.control_period_s), q_IB_(c.q_IB_a_priori) {}

void SnapshotEstimator::Estimate(const TruthSample& truth, Measurement& m) {
  covariance_valid_ = false;
  if (started_) q_IB_ = (q_IB_ * QuaternionFromRotationVector(m.w_BI_B_rad_s * dt_s_)).normalized();
  started_ = true;
  if (observations_.Collect(m) == 2) {
    const AttitudeSolution s = method_ == Method::kTriad
                                   ? Triad(observations_.first(), observations_.second())
                                   : Quest(std::span<const VectorObservation>(observations_.data(), 2));
    if (s.valid) {
      q_IB_ = s.q_IB;
      P_B_rad2_ = s.P_B_rad2;
      covariance_valid_ = true;
    }
  }
  WriteAttitudeEstimate(truth, q_IB_, m.w_BI_B_rad_s, m);
}

bool SnapshotEstimator::Covariance(Eigen::Matrix3d& P) const {
  if (covariance_valid_) P = P_B_rad2_;
  return covariance_valid_;
}

MekfConfig MekfConfigOf(const EstimatorContext& c) {
  const AttitudeKnowledgeConfig& a = c.config.attitude;
  MekfConfig m;
  m.gyro_arw_rad_per_sqrt_s = RadPerSqrtSFromDegPerSqrtH(a.gyro_arw_deg_per_sqrt_h);
  m.gyro_rrw_rad_per_s_1p5 = RadPerS1p5FromDegPerH1p5(a.gyro_rrw_deg_per_h_1p5);
  m.initial_bias_sigma_rad_s = a.initial_bias_sigma_rad_s;
  m.magnetometer_model_error_sigma_rad = 0.0;  // already in the observation's σ (ObservationSet)
  m.Validate();
  return m;
}

MekfEstimator::MekfEstimator(const EstimatorContext& c)
    : observations_(c),
      filter_(MekfConfigOf(c)),
      dt_s_(c.control_period_s),
      q_IB_a_priori_(c.q_IB_a_priori),
      initial_attitude_sigma_rad_(c.config.attitude.initial_attitude_sigma_rad),
      initial_bias_sigma_rad_s_(c.config.attitude.initial_bias_sigma_rad_s) {}

void MekfEstimator::Initialise() {
  if (observations_.has_magnetometer() && observations_.has_sun() &&
      filter_.InitialiseFromTriad(observations_.first(), observations_.second())) {
    return;
  }
  Matrix6d P = Matrix6d::Zero();
  P.topLeftCorner<3, 3>().diagonal().setConstant(initial_attitude_sigma_rad_ * initial_attitude_sigma_rad_);
  P.bottomRightCorner<3, 3>().diagonal().setConstant(initial_bias_sigma_rad_s_ * initial_bias_sigma_rad_s_);
  filter_.Initialise(q_IB_a_priori_, Eigen::Vector3d::Zero(), P);
}

void MekfEstimator::Estimate(const TruthSample& truth, Measurement& m) {
  observations_.Collect(m);
  Eigen::Vector3d w = m.w_BI_B_rad_s;
  if (!filter_.initialised()) {
    Initialise();
    q_IB_a_priori_ = filter_.q_IB();  // a later re-initialisation starts from the last estimate
  } else {
    filter_.Propagate(m.w_BI_B_rad_s, dt_s_);
    if (observations_.has_magnetometer()) filter_.UpdateVector(observations_.magnetometer());
    if (observations_.has_sun()) filter_.UpdateVector(observations_.sun());
    w = m.w_BI_B_rad_s - filter_.bias_rad_s();
    if (filter_.initialised()) q_IB_a_priori_ = filter_.q_IB();
  }
  WriteAttitudeEstimate(truth, filter_.q_IB(), w, m);
}

bool MekfEstimator::Covariance(Eigen::Matrix3d& P) const {
  if (!filter_.initialised()) return false;
  P = filter_.covariance().topLeftCorner<3, 3>();
  return true;
}

}  // namespace magsim
