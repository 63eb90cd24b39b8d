#include "sensor_suite.hpp"

namespace magsim {

SensorSuite::SensorSuite(const SensorsConfig& config, std::uint64_t run_seed, double control_period_s) {
  for (const SensorEntry& entry : kSensors) {
    if (auto stage = entry.make(config, run_seed, control_period_s)) sensors_.push_back(std::move(stage));
  }
}

}  // namespace magsim
