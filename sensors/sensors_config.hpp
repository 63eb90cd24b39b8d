#pragma once
/// Section `sensors`: each sensor's error model (an ideal sensor reports the truth) and the
/// attitude knowledge of the truth_plus_noise estimator (estimation/truth_plus_noise.hpp).
#include <optional>

#include "core/schema.hpp"
#include "sensors/attitude_knowledge.hpp"
#include "sensors/gyro_stage.hpp"
#include "sensors/magnetometer.hpp"
#include "sensors/sun_sensor_stage.hpp"

namespace magsim {

struct SensorsConfig {
  MagnetometerConfig magnetometer;
  std::optional<GyroStageConfig> gyro;              ///< absent: the flight software reads the true rate
  std::optional<SunSensorStageConfig> sun_sensor;   ///< absent: no sun sensor
  AttitudeKnowledgeConfig attitude;

  template <class V>
  void Describe(V& v) {
    v(schema::Section("magnetometer", magnetometer));
    v(schema::OptionalSection("gyro", gyro).Doc("rate gyro (Farrenkopf model); its reading replaces the true rate"));
    v(schema::OptionalSection("sun_sensor", sun_sensor).Doc("coarse or fine sun sensor (the run then computes the Sun)"));
    v(schema::Section("attitude", attitude));
  }
};

}  // namespace magsim
