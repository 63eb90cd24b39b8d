#include "loop_sensors.hpp"

namespace magsim {

LoopSensors::LoopSensors(const SensorsConfig& c, bool field_from_magnetometer, std::uint64_t run_seed)
    : magnetometer_(c.magnetometer),
      attitude_(c.attitude),
      magnetometer_noise_(run_seed, "magnetometer"),
      attitude_noise_(run_seed, "attitude"),
      field_from_magnetometer_(field_from_magnetometer),
      attitude_ideal_(!(c.attitude.noise_rad > 0.0)),
      magnetometer_ideal_(c.magnetometer.Ideal()) {}

}  // namespace magsim
