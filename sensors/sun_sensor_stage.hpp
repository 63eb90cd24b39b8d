#pragma once
/// A sun sensor (sensors/sun_sensor.hpp: coarse cosine heads or a fine two-axis sensor) as a sensor
/// stage, section `sensors.sun_sensor`. It reads the TRUE Sun direction in body axes and the
/// illuminated fraction ν from the TruthSample (the run then computes the Sun: environment/sun.hpp,
/// environment/shadow.hpp) and writes Measurement::sun_B, sun_valid and sun_new. Invalid in eclipse
/// (ν below min_illuminated_fraction) and with the Sun outside the field of view. Earth albedo and
/// Earth infrared on the heads are NOT modelled (nor the penumbra's shift of the Sun's centre, nor the
/// 1/r² change of the solar flux): a coarse sensor in a real orbit sees a brighter Earth than this.
/// The stage runs at control samples: its period is the control period or a whole multiple of it
/// (sample_period_s: 0 = the control period), the reading held in between. Noise from the stream
/// "sun_sensor" of the run seed.
#include <array>
#include <cstdint>
#include <vector>

#include "core/constants.hpp"
#include "core/random_stream.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"
#include "sensors/sample_clock.hpp"
#include "sensors/sensor_stage.hpp"
#include "sensors/sun_sensor.hpp"

namespace magsim {

enum class SunSensorType { kCoarse, kFine };
inline constexpr std::array<EnumName<SunSensorType>, 2> kSunSensorTypeNames{
    {{SunSensorType::kCoarse, "coarse"}, {SunSensorType::kFine, "fine"}}};

struct SunSensorHead {                      // one entry of `sensors.sun_sensor.heads`
  std::array<double, 3> normal{1, 0, 0};    ///< outward normal in body axes (normalised on use) [-]

  template <class V>
  void Describe(V& v) {
    v(schema::Vector3("normal", normal).In(schema::Range::Closed(-1, 1)).Required()
          .Doc("outward normal of the head in body axes (normalised on use; not zero)"));
  }
};

struct SunSensorStageConfig {                          // section `sensors.sun_sensor`
  SunSensorType type{SunSensorType::kCoarse};
  // Coarse heads.
  std::vector<SunSensorHead> heads;                    ///< empty: six heads on ±x, ±y, ±z
  double coarse_fov_rad{80.0 * kDegToRad};             ///< head cone half-angle [rad]
  double noise_fraction{0.0};                          ///< 1σ per head, fraction of full scale [-]
  double bias_fraction{0.0};                           ///< offset per head, fraction of full scale [-]
  double detection_threshold{0.05};                    ///< heads below this output are unused [-]
  double coarse_min_illuminated_fraction{0.5};         ///< ν below this: invalid [-]
  // Fine sensor.
  std::array<double, 3> mounting_rad{0, 0, 0};         ///< 3-2-1 angles of S relative to B [rad]
  double fine_fov_rad{60.0 * kDegToRad};               ///< half-angle of the square FOV [rad]
  double noise_rad{0.0};                               ///< 1σ per angle [rad]
  double bias_alpha_rad{0.0};                          ///< bias of α [rad]
  double bias_beta_rad{0.0};                           ///< bias of β [rad]
  double resolution_rad{0.0};                          ///< quantisation of α, β, 0 = none [rad]
  double fine_min_illuminated_fraction{0.99};          ///< ν below this: invalid [-]
  double sample_period_s{0.0};                         ///< 0 = the control period [s]

  template <class V>
  void Describe(V& v) {
    using namespace schema;
    using schema::Range;
    v(Enum("type", type, kSunSensorTypeNames)
          .Doc("coarse: cosine heads, least-squares direction; fine: two-axis sensor (albedo not modelled)"));
    v.When(type == SunSensorType::kCoarse, "type: coarse", [&] {
      v(List("heads", heads).Doc("heads {normal: [x, y, z]}, 3 to 16; absent = six heads on ±x, ±y, ±z"));
      v(Number("fov_deg", coarse_fov_rad).Unit(units::kDegrees).In(Range::LeftOpen(0, 90)).Doc("each head's cone half-angle"));
      v(Number("noise_fraction", noise_fraction).In(Range::Closed(0, 0.5)).Doc("white noise 1σ per head, fraction of full scale"));
      v(Number("bias_fraction", bias_fraction).In(Range::Closed(-0.5, 0.5)).Doc("offset of every head, fraction of full scale"));
      v(Number("detection_threshold", detection_threshold).In(Range::Closed(0, 0.9))
            .Doc("heads below this output are not used; keep it above bias + 3 noise"));
      v(Number("min_illuminated_fraction", coarse_min_illuminated_fraction).In(Range::LeftOpen(0, 1))
            .Doc("ν below this is eclipse: no reading"));
    });
    v.When(type == SunSensorType::kFine, "type: fine", [&] {
      v(Vector3("mounting_deg", mounting_rad).Unit(units::kDegrees).In(Range::Closed(-180, 180))
            .Doc("3-2-1 angles (x, y, z) of the sensor frame relative to B; boresight +z of the sensor"));
      v(Number("fov_deg", fine_fov_rad).Unit(units::kDegrees).In(Range::LeftOpen(0, 80)).Doc("half-angle of the square FOV per axis"));
      v(Number("noise_deg", noise_rad).Unit(units::kDegrees).In(Range::Closed(0, 0.57)).Doc("white noise 1σ per angle"));
      v(Number("bias_alpha_deg", bias_alpha_rad).Unit(units::kDegrees).In(Range::Closed(-0.57, 0.57)).Doc("constant bias of α"));
      v(Number("bias_beta_deg", bias_beta_rad).Unit(units::kDegrees).In(Range::Closed(-0.57, 0.57)).Doc("constant bias of β"));
      v(Number("resolution_deg", resolution_rad).Unit(units::kDegrees).In(Range::Closed(0, 0.57))
            .Doc("quantisation step of α and β (0 = none)"));
      v(Number("min_illuminated_fraction", fine_min_illuminated_fraction).In(Range::LeftOpen(0, 1))
            .Doc("ν below this: no reading (the default keeps it out of the penumbra)"));
    });
    v(Number("sample_period_s", sample_period_s).Unit(units::kSeconds).In(Range::Closed(0, 100))
          .Doc("sensor period: 0 = the control period, else a whole multiple of it"));
  }
  void Validate(const schema::Checker& check) const;

  /// The models' configurations for a sensor that samples every period_s [s].
  CoarseSunSensorConfig Coarse(double period_s) const;
  FineSunSensorConfig Fine(double period_s) const;
};

class SunSensorStage final : public SensorStage {
 public:
  /// period_s: the resolved period (sample_period_s, or the control period for 0) [s].
  SunSensorStage(const SunSensorStageConfig& config, double period_s, std::uint64_t run_seed);
  void Sample(const TruthSample& truth, Measurement& m) override;

 private:
  SunSensorType type_;
  CoarseSunSensor coarse_;
  FineSunSensor fine_;
  SampleClock clock_;
  RandomStream noise_;
  Eigen::Vector3d s_B_{Eigen::Vector3d::Zero()};
  bool valid_{false};
};

}  // namespace magsim
