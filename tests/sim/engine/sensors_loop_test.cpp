// Sensors in the closed loop. Truth values, per test:
// - mag == igrf with ideal sensors: the ideal magnetometer returns the true body field bit for bit
//   and the igrf loop's model IS the truth, so both loops do the same arithmetic (identity);
// - zero attitude noise / ideal sensor keys change nothing: byte identity with the run without them;
// - duty cycle: the sensor samples at the end of the off window, so with duty < 1 the reading equals
//   the true field exactly; with duty = 1 it is offset by exactly C_rod · (the dipole the rods held
//   during the step before the sample) (docs/conventions.md reading model);
// - seeds: the same seed gives the same bytes, different seeds different noise (stream definition).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "core/input_error.hpp"
#include "tests/support/loop_samples.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/outputs/run_writer.hpp"
#include "sim/outputs/run_outputs.hpp"
#include "sim/config/scenario_config.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

namespace fs = std::filesystem;
using magsim_test::ReadText;
const std::string kPaperConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";
const std::string kFourLoops =
    "loops=[{name: ideal, actuation: ideal}, {name: dipole, actuation: allocation, model: {model: IGRF12, kind: dipole}},"
    " {name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}},"
    " {name: mag, actuation: allocation, field: magnetometer}]";

ScenarioConfig Short(std::vector<std::string> sets) {
  sets.insert(sets.begin(), "duration_s=600");
  return LoadScenarioConfig(kPaperConfig, sets);
}

fs::path TempDir(const std::string& name) {
  return fs::temp_directory_path() / ("magsim_sensors_" + std::to_string(::getpid()) + "_" + name);
}

TEST(SensorsLoop, IdealMagnetometerLoopEqualsTheIgrfLoop) {
  const ScenarioConfig c = Short({kFourLoops, "output.log_interval_s=0"});
  const RunSummary s = RunClosedLoop(c);
  const LoopMetrics& igrf = s.loops[2];
  const LoopMetrics& mag = s.loops[3];
  ASSERT_EQ(mag.name, "mag");
  EXPECT_EQ(mag.effort_applied_Nms, igrf.effort_applied_Nms);
  EXPECT_EQ(mag.dipole_energy_A2m4s, igrf.dipole_energy_A2m4s);
  EXPECT_EQ(mag.final_attitude_rad, igrf.final_attitude_rad);
  const auto penalties = ComputeLoopPenalties(s, "igrf");
  ASSERT_EQ(penalties.size(), 2u);
  EXPECT_EQ(penalties[1].first, "mag");
  EXPECT_EQ(penalties[1].second.roll_yaw, 0.0);
}

TEST(SensorsLoop, IdealSensorKeysLeaveEveryOutputByteIdentical) {
  const fs::path a = TempDir("plain"), b = TempDir("keys");
  fs::remove_all(a);
  fs::remove_all(b);
  RunAndWrite(Short({}), a.string());
  RunAndWrite(Short({"sensors.attitude.noise_deg=0", "sensors.magnetometer.noise_nT=0", "seed=12345",
                     "actuators.rods.duty_cycle=1", "actuators.rods.axes=[x, z]"}),
              b.string());
  for (const char* f : {"ideal.csv", "dipole.csv", "igrf.csv", "summary.csv"}) {
    EXPECT_EQ(ReadText((a / f).string()), ReadText((b / f).string())) << f;
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

// The mag loop's logged reading against the true field, with a rod-coupling matrix.
struct ReadingCheck {
  double max_plain_diff_nT{0.0};     ///< max |b − B_true| [nT]
  double max_coupling_diff_nT{0.0};  ///< max |b − B_true − C·m_prev| [nT]
  double max_coupling_nT{0.0};       ///< max |C·m_prev| [nT]
  double mean_on_fraction{0.0};
};
ReadingCheck CheckReadings(double duty) {
  // C_rod = diag(2, 3, 4) nT/(A·m²): the rods' own field at the sensor.
  const ScenarioConfig c = Short({kFourLoops, "output.log_interval_s=0.5", "sensors.magnetometer.rod_coupling_nT_per_Am2=[2, 3, 4]",
                                  "actuators.rods.duty_cycle=" + std::to_string(duty)});
  ReadingCheck r;
  Eigen::Vector3d m_prev = Eigen::Vector3d::Zero();
  long long rows = 0;
  RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t loop, const magsim_test::LoopSample& x) {
    if (c.loops[loop].name != "mag" || x.time_s >= c.duration_s) return;
    const Eigen::Vector3d coupling = Eigen::Vector3d(2, 3, 4).cwiseProduct(m_prev) * 1e-9;
    const Eigen::Vector3d d = (x.b_meas_B_T - x.B_true_B_T) * 1e9;
    r.max_plain_diff_nT = std::max(r.max_plain_diff_nT, d.norm());
    r.max_coupling_diff_nT = std::max(r.max_coupling_diff_nT, (d - coupling * 1e9).norm());
    r.max_coupling_nT = std::max(r.max_coupling_nT, coupling.norm() * 1e9);
    r.mean_on_fraction += x.rod_on_fraction;
    ++rows;
    // The step's mean dipole (delivered) is what the rods held; at duty 1 that is the whole step.
    m_prev = Eigen::Vector3d(x.m_B_Am2.x(), x.m_y_B_Am2, x.m_B_Am2.z());
  }));
  r.mean_on_fraction /= static_cast<double>(rows);
  return r;
}

TEST(SensorsLoop, DutyCycledRodsDoNotDisturbTheReading) {
  // Control period = step (0.5 s): duty 0.6 means each step is on for 60 % of its length.
  const ReadingCheck r = CheckReadings(0.6);
  EXPECT_EQ(r.max_plain_diff_nT, 0.0);   // sampled with the rods off: exactly the true field
  EXPECT_GT(r.max_coupling_nT, 1.0);     // the coupling would have been visible
  EXPECT_NEAR(r.mean_on_fraction, 0.6, 1e-12);
}

TEST(SensorsLoop, AlwaysOnRodsOffsetTheReadingByTheCouplingTerm) {
  const ReadingCheck r = CheckReadings(1.0);
  EXPECT_GT(r.max_coupling_nT, 1.0);
  // Round-off of B + C·m at |B| ≈ 5e4 nT: a few ulps, ~1e-11 nT.
  EXPECT_LT(r.max_coupling_diff_nT, 1e-9);
}

std::string NoisyLog(std::uint64_t seed) {
  const ScenarioConfig c = Short({kFourLoops, "output.log_interval_s=10", "sensors.magnetometer.noise_nT=100",
                                  "sensors.attitude.noise_deg=0.05", "seed=" + std::to_string(seed)});
  const fs::path d = TempDir("seed" + std::to_string(seed));
  fs::remove_all(d);
  RunAndWrite(c, d.string());
  const std::string text = ReadText((d / "mag.csv").string()) + ReadText((d / "summary.csv").string());
  fs::remove_all(d);
  return text;
}

TEST(SensorsLoop, SameSeedSameBytesDifferentSeedDifferentNoise) {
  const std::string a = NoisyLog(1), b = NoisyLog(1), c = NoisyLog(2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(SensorsLoop, BadSensorKeysNameTheKeyAndRule) {
  const auto message = [](const std::string& set) {
    try {
      LoadScenarioConfig(kPaperConfig, {set});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("sensors.magnetometer.noise_nT=-1").find("sensors.magnetometer.noise_nT = -1: must be within [0, 100000] nT"),
            std::string::npos);
  EXPECT_NE(message("sensors.magnetometer.colour=1").find("sensors.magnetometer.colour"), std::string::npos);
  EXPECT_NE(message("actuators.rods.duty_cycle=0").find("must be within (0, 1]"), std::string::npos);
  EXPECT_NE(message("actuators.rods.axes=[x, x]").find("lists an axis twice"), std::string::npos);
  EXPECT_NE(message("actuators.rods.axes=[y]").find("eq24 and least_squares need rods on x and z"), std::string::npos);
  EXPECT_NE(message("seed=-3").find("seed = -3: must be a whole number"), std::string::npos);
  EXPECT_NE(message("penalty.reference=nope").find("must name one of the loops"), std::string::npos);
  EXPECT_NE(message("sensors.attitude.noise_deg=20").find("must be within [0, 10] °"), std::string::npos);
}

}  // namespace
}  // namespace magsim
