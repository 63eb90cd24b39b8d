#pragma once
/// The magnetometer (magnetometer.hpp) as a sensor stage: reads the TRUE field in body axes plus the
/// rods' field while they are on, draws its noise from the stream "magnetometer" of the run seed.
#include <cstdint>

#include "core/random_stream.hpp"
#include "sensors/magnetometer.hpp"
#include "sensors/sensor_stage.hpp"

namespace magsim {

class MagnetometerStage final : public SensorStage {
 public:
  MagnetometerStage(const MagnetometerConfig& config, std::uint64_t run_seed)
      : magnetometer_(config), noise_(run_seed, "magnetometer") {}
  void Sample(const TruthSample& truth, Measurement& m) override {
    m.b_meas_B_T = magnetometer_.Read(truth.B_true_B_T, truth.m_rods_on_B_Am2, noise_);
  }

 private:
  Magnetometer magnetometer_;
  RandomStream noise_;
};

}  // namespace magsim
