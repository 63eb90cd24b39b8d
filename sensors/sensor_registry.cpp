// The sensor registry (sensor_stage.hpp): one line per sensor.
#include "sensors/gyro_stage.hpp"
#include "sensors/magnetometer_stage.hpp"
#include "sensors/sensors_config.hpp"
#include "sensors/sun_sensor_stage.hpp"

namespace magsim {
namespace {

double PeriodOf(double sample_period_s, double control_period_s) {
  return sample_period_s > 0.0 ? sample_period_s : control_period_s;
}

std::unique_ptr<SensorStage> MakeMagnetometer(const SensorsConfig& c, std::uint64_t seed, double /*control_period_s*/) {
  if (c.magnetometer.Ideal()) return nullptr;
  return std::make_unique<MagnetometerStage>(c.magnetometer, seed);
}

std::unique_ptr<SensorStage> MakeGyro(const SensorsConfig& c, std::uint64_t seed, double control_period_s) {
  if (!c.gyro) return nullptr;
  const double period_s = PeriodOf(c.gyro->sample_period_s, control_period_s);
  c.gyro->Model(period_s).Validate();
  return std::make_unique<GyroStage>(*c.gyro, period_s, seed);
}

std::unique_ptr<SensorStage> MakeSunSensor(const SensorsConfig& c, std::uint64_t seed, double control_period_s) {
  if (!c.sun_sensor) return nullptr;
  const double period_s = PeriodOf(c.sun_sensor->sample_period_s, control_period_s);
  if (c.sun_sensor->type == SunSensorType::kCoarse) {
    c.sun_sensor->Coarse(period_s).Validate();
  } else {
    c.sun_sensor->Fine(period_s).Validate();
  }
  return std::make_unique<SunSensorStage>(*c.sun_sensor, period_s, seed);
}

}  // namespace

const std::array<SensorEntry, 3> kSensors{{
    {"magnetometer", "three-axis magnetometer: noise, bias, misalignment, scale, quantization, range, rod coupling",
     &MakeMagnetometer},
    {"gyro", "rate gyro, Farrenkopf model: angle and rate random walk, bias, scale factor, quantisation, saturation",
     &MakeGyro},
    {"sun_sensor", "coarse cosine heads or a fine two-axis sun sensor; invalid in eclipse and outside the FOV",
     &MakeSunSensor},
}};

}  // namespace magsim
