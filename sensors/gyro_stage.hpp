#pragma once
/// The rate gyro (sensors/gyro.hpp, Farrenkopf's model in its discrete form) as a sensor stage,
/// section `sensors.gyro`. Its reading REPLACES the body rate the flight software reads
/// (Measurement::w_BI_B_rad_s): the laws, the mode exits and the estimators fly on it.
///
/// The gyro reports the mean rate over its sample interval; the stage computes that truth from the
/// attitude change between its samples, ω̄ = φ / Δt with q_IB(t_k) = q_IB(t_{k−1}) ⊗ exp(φ/2)
/// (core/rotation_vector.hpp; exact for a constant rate, and what an integrating gyro measures for
/// any motion up to its sensed axis drifting within the interval). The first sample (no previous
/// attitude) uses the instantaneous true rate. The stage runs at control samples, so the gyro period
/// is the control period or a whole multiple of it (sample_period_s: 0 = the control period; the
/// reading is held between its samples). Noise from the stream "gyro" of the run seed.
#include <array>
#include <cstdint>
#include <limits>

#include <Eigen/Geometry>

#include "core/random_stream.hpp"
#include "core/rotation_vector.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"
#include "sensors/gyro.hpp"
#include "sensors/sample_clock.hpp"
#include "sensors/sensor_stage.hpp"

namespace magsim {

struct GyroStageConfig {                               // section `sensors.gyro`
  double arw_deg_per_sqrt_h{0.0};                      ///< σ_v [°/√h]
  double rrw_deg_per_h_1p5{0.0};                       ///< σ_u [°/h^1.5]
  std::array<double, 3> initial_bias_deg_h{0, 0, 0};   ///< β(0) per axis [°/h]
  std::array<double, 3> scale_factor{0, 0, 0};         ///< fractional scale error per axis [-]
  double resolution_deg_s{0.0};                        ///< quantisation step, 0 = none [°/s]
  double range_deg_s{std::numeric_limits<double>::infinity()};  ///< saturation per axis [°/s]
  double sample_period_s{0.0};                         ///< 0 = the control period [s]

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    // The gyro model keeps datasheet units (sensors/gyro.hpp converts once): unit factor 1.
    v(Number("arw_deg_per_sqrt_h", arw_deg_per_sqrt_h).Unit({"°/√h", 1.0}).In(Range::Closed(0, 100))
          .Doc("angle random walk σ_v (white rate noise)"));
    v(Number("rrw_deg_per_h_1p5", rrw_deg_per_h_1p5).Unit({"°/h^1.5", 1.0}).In(Range::Closed(0, 1e6))
          .Doc("rate random walk σ_u (the bias's random walk)"));
    v(Vector3("initial_bias_deg_h", initial_bias_deg_h).Unit({"°/h", 1.0}).In(Range::Closed(-36000, 36000))
          .Doc("bias at t = 0 per body axis"));
    v(Vector3("scale_factor", scale_factor).In(Range::Closed(-0.1, 0.1)).Doc("fractional scale-factor error per axis"));
    v(Number("resolution_deg_s", resolution_deg_s).Unit({"°/s", 1.0}).In(Range::Closed(0, 1))
          .Doc("quantisation step per axis (0 = none)"));
    v(Number("range_deg_s", range_deg_s).Unit({"°/s", 1.0}).In(Range::PositiveOrUnlimited())
          .Doc("saturation per axis"));
    v(Number("sample_period_s", sample_period_s).Unit(units::kSeconds).In(Range::Closed(0, 10))
          .Doc("gyro period: 0 = the control period, else a whole multiple of it"));
  }

  /// The model's configuration for a gyro that samples every period_s [s].
  GyroConfig Model(double period_s) const {
    GyroConfig g;
    g.arw_deg_per_sqrt_h = arw_deg_per_sqrt_h;
    g.rrw_deg_per_h_1p5 = rrw_deg_per_h_1p5;
    g.initial_bias_deg_h = initial_bias_deg_h;
    g.scale_factor = scale_factor;
    g.resolution_deg_s = resolution_deg_s;
    g.range_deg_s = range_deg_s;
    g.sample_period_s = period_s;
    return g;
  }
};

class GyroStage final : public SensorStage {
 public:
  /// period_s: the resolved gyro period (sample_period_s, or the control period for 0) [s].
  GyroStage(const GyroStageConfig& config, double period_s, std::uint64_t run_seed)
      : gyro_(config.Model(period_s)), clock_(period_s), noise_(run_seed, "gyro") {}

  void Sample(const TruthSample& truth, Measurement& m) override {
    const Eigen::Quaterniond q_IB(truth.R_BI.transpose());
    if (clock_.Due(truth.t_s)) {
      Eigen::Vector3d w_mean = truth.w_BI_B_rad_s;
      if (have_previous_ && truth.t_s > previous_t_s_) {
        w_mean = RotationVectorFromQuaternion(previous_q_IB_.conjugate() * q_IB) / (truth.t_s - previous_t_s_);
      }
      reading_ = gyro_.Sample(truth.t_s, w_mean, noise_);
      previous_q_IB_ = q_IB;
      previous_t_s_ = truth.t_s;
      have_previous_ = true;
    }
    m.w_BI_B_rad_s = reading_.w_B_rad_s;
  }

  /// The true bias after the last sample (for the estimators' error against the truth) [rad/s].
  const Eigen::Vector3d& true_bias_rad_s() const { return gyro_.bias_rad_s(); }

 private:
  Gyro gyro_;
  SampleClock clock_;
  RandomStream noise_;
  GyroReading reading_;
  Eigen::Quaterniond previous_q_IB_{Eigen::Quaterniond::Identity()};
  double previous_t_s_{0.0};
  bool have_previous_{false};
};

}  // namespace magsim
