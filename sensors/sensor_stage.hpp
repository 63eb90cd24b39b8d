#pragma once
/// A sensor of a loop's flight software as a stage: at each control sample it reads the truth and
/// writes its part of the Measurement (sensors/measurement.hpp). The sensors of a run come from the
/// registry (sensor_registry.cpp), one line per sensor: a sensor whose configuration asks for no
/// error is not built, and the suite reports the truth in its place (sensor_suite.hpp).
#include <array>
#include <cstdint>
#include <memory>
#include <string_view>

#include "sensors/measurement.hpp"

namespace magsim {

struct SensorsConfig;

class SensorStage {
 public:
  virtual ~SensorStage() = default;
  /// One control sample: writes this sensor's reading into `measurement`. Never throws.
  virtual void Sample(const TruthSample& truth, Measurement& measurement) = 0;
};

struct SensorEntry {
  std::string_view name;   ///< the section under `sensors`
  std::string_view doc;
  /// The stage for `config`, or null when the sensor is ideal (the truth is then reported).
  /// `run_seed` seeds its noise stream, named after the sensor; `control_period_s` is the period of
  /// the samples the stage is called at [s] (a sensor period of 0 means it).
  std::unique_ptr<SensorStage> (*make)(const SensorsConfig& config, std::uint64_t run_seed, double control_period_s);
};

extern const std::array<SensorEntry, 3> kSensors;

}  // namespace magsim
