#pragma once
/// Section `sensors`: each sensor's error model (an ideal sensor reports the truth) and the
/// attitude knowledge of the truth_plus_noise estimator (estimation/truth_plus_noise.hpp).
#include "core/schema.hpp"
#include "sensors/attitude_knowledge.hpp"
#include "sensors/magnetometer.hpp"

namespace magsim {

struct SensorsConfig {
  MagnetometerConfig magnetometer;
  AttitudeKnowledgeConfig attitude;

  template <class V>
  void Describe(V& v) {
    v(schema::Section("magnetometer", magnetometer));
    v(schema::Section("attitude", attitude));
  }
};

}  // namespace magsim
