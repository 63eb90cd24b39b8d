#include "sensor_suite.hpp"

namespace magsim {

SensorSuite::SensorSuite(const SensorsConfig& config, std::uint64_t run_seed) {
  for (const SensorEntry& entry : kSensors) {
    if (auto stage = entry.make(config, run_seed)) sensors_.push_back(std::move(stage));
  }
}

}  // namespace magsim
