// The sensor registry (sensor_stage.hpp): one line per sensor.
#include "sensors/magnetometer_stage.hpp"
#include "sensors/sensors_config.hpp"

namespace magsim {
namespace {

std::unique_ptr<SensorStage> MakeMagnetometer(const SensorsConfig& c, std::uint64_t seed) {
  if (c.magnetometer.Ideal()) return nullptr;
  return std::make_unique<MagnetometerStage>(c.magnetometer, seed);
}

}  // namespace

const std::array<SensorEntry, 1> kSensors{{
    {"magnetometer", "three-axis magnetometer: noise, bias, misalignment, scale, quantization, range, rod coupling",
     &MakeMagnetometer},
}};

}  // namespace magsim
