// On-board attitude determination in the closed loop (sensors.attitude.estimator: triad | quest |
// mekf; sensors.gyro, sensors.sun_sensor). Truth values, per test:
// - exact sensors and an exact reference: the magnetometer reading is R_BI B_I and the sun sensor's
//   direction R_BI s_I exactly (coarse heads without noise are exact, sensors/sun_sensor.hpp), so
//   TRIAD and QUEST return the true attitude up to round-off (identity);
// - NEES: a consistent filter's NEES is χ² with 3 dof, inside its 95 % band [0.216, 9.35] at 95 % of
//   the samples, with mean 3 (closed form of the χ² distribution);
// - the dipole's direction is ~10° off the full field while IGRF-12 is the truth here, so the dipole
//   loop's determination error exceeds the igrf loop's (invariant: the direction of the model error);
// - bad keys: the loader names the key and the rule (exit 2 from the CLI).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/engine/closed_loop.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

const std::string kPaperConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";
const std::string kShipped = std::string(MAGSIM_SOURCE_DIR) + "/configs/determination_mekf.yaml";
// Fourteen coarse heads (the six faces and the eight corners) with a 90° field of view: at least
// three spanning heads see the Sun in every direction, so the reading is valid whenever sunlit.
const std::string kFourteenHeads =
    "sensors.sun_sensor={type: coarse, fov_deg: 90, detection_threshold: 0.01, heads: [{normal: [1, 0, 0]}, "
    "{normal: [-1, 0, 0]}, {normal: [0, 1, 0]}, {normal: [0, -1, 0]}, {normal: [0, 0, 1]}, {normal: [0, 0, -1]}, "
    "{normal: [1, 1, 1]}, {normal: [1, 1, -1]}, {normal: [1, -1, 1]}, {normal: [1, -1, -1]}, {normal: [-1, 1, 1]}, "
    "{normal: [-1, 1, -1]}, {normal: [-1, -1, 1]}, {normal: [-1, -1, -1]}]}";
const std::string kIdealAndIgrf =
    "loops=[{name: ideal, actuation: ideal}, {name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}}]";

const EstimationMetrics& DeterminationOf(const RunSummary& s, std::size_t loop) {
  EXPECT_TRUE(s.loops[loop].estimation.has_value()) << s.loops[loop].name;
  return *s.loops[loop].estimation;
}

TEST(DeterminationLoop, ExactSensorsAndReferenceGiveTheTrueAttitude) {
  // The paper's orbit (RAAN 0°, β ≈ 67°) has no eclipse in its first 3000 s: every sample is sunlit.
  for (const char* estimator : {"triad", "quest"}) {
    const ScenarioConfig c = LoadScenarioConfig(
        kPaperConfig, {"duration_s=3000", "output.log_interval_s=0", kIdealAndIgrf, kFourteenHeads,
                       std::string("sensors.attitude={estimator: ") + estimator + "}"});
    const RunSummary s = RunClosedLoop(c);
    for (std::size_t i = 0; i < 2; ++i) {
      const EstimationMetrics& e = DeterminationOf(s, i);
      ASSERT_EQ(e.eclipse.samples, 0) << estimator;
      ASSERT_EQ(e.whole.samples, 6000) << estimator;
      // Tolerance 1e-12 rad: TRIAD and QUEST reproduce exact vectors to ≤ 1.4e-13 rad
      // (tests/estimation/), and the error passes through two quaternion–matrix conversions.
      EXPECT_LT(e.whole.Max_rad(), 1e-12) << estimator << " " << s.loops[i].name;
      EXPECT_EQ(e.rate.Max_rad(), 0.0) << estimator;  // no gyro: the true rate is read
      EXPECT_EQ(e.nees_samples, 6000) << estimator;   // a covariance at every sample
    }
    // The loops fly on the estimate: the same maneuver as with exact knowledge, to round-off.
    const RunSummary exact = RunClosedLoop(LoadScenarioConfig(kPaperConfig, {"duration_s=3000", "output.log_interval_s=0", kIdealAndIgrf}));
    for (std::size_t i = 0; i < 2; ++i) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(s.loops[i].final_attitude_rad[k], exact.loops[i].final_attitude_rad[k], 1e-9) << estimator;
      }
    }
  }
}

TEST(DeterminationLoop, MekfWithExactSensorsStaysAtTheTruth) {
  // No gyro: the MEKF propagates with the true rate at the sample, held over the 0.5 s period, and
  // updates with exact vectors at σ = 0.01°. Its only error is that of holding the rate, at most
  // |ω̇| Δt²/2 per period with |ω̇| ≤ |T_c| / I_min ≤ 0.2 N·m / 20 kg·m² (the derivative kick at t = 0):
  // ≤ 1.25e-3 rad, which the next updates remove only in part (the filter, told σ_v = 0.01 °/√h,
  // trusts its propagation). Bound: max ≤ 1.25e-3 rad; measured 5.5e-4 rad max, 6.7e-5 rad RMS.
  // The RMS bound 1e-4 rad is the measured value with 50 % margin, not a closed form.
  const ScenarioConfig c = LoadScenarioConfig(
      kPaperConfig, {"duration_s=3000", "output.log_interval_s=0", kIdealAndIgrf, kFourteenHeads,
                     "sensors.attitude={estimator: mekf, magnetometer_sigma_deg: 0.01, sun_sensor_sigma_deg: 0.01}"});
  const RunSummary s = RunClosedLoop(c);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LT(DeterminationOf(s, i).whole.Max_rad(), 1.25e-3) << s.loops[i].name;
    EXPECT_LT(DeterminationOf(s, i).whole.Rms_rad(), 1e-4) << s.loops[i].name;
  }
}

TEST(DeterminationLoop, ShippedMekfConfigIsConsistentAndChargesTheDipole) {
  const ScenarioConfig c = LoadScenarioConfig(kShipped, {"output.log_interval_s=0"});
  const RunSummary s = RunClosedLoop(c);
  ASSERT_EQ(s.loops.size(), 3u);
  for (const LoopMetrics& L : s.loops) EXPECT_EQ(L.status, "ok") << L.name;
  const EstimationMetrics& ideal = DeterminationOf(s, 0);
  const EstimationMetrics& dipole = DeterminationOf(s, 1);
  const EstimationMetrics& igrf = DeterminationOf(s, 2);
  // The orbit passes through the Earth's shadow: both sets have samples.
  EXPECT_GT(igrf.eclipse.samples, 1000);
  EXPECT_GT(igrf.sunlit.samples, 1000);
  // An exact on-board model (ideal: the truth's field; igrf: IGRF-12 = the truth): consistent NEES.
  for (const EstimationMetrics* e : {&ideal, &igrf}) {
    EXPECT_EQ(e->nees_samples, e->whole.samples);
    EXPECT_GT(e->NeesInBandFraction(), 0.90);
    EXPECT_GT(e->NeesMean(), 2.5);
    EXPECT_LT(e->NeesMean(), 4.0);
  }
  // The dipole's direction error enters every magnetometer update.
  EXPECT_GT(dipole.whole.Rms_rad(), 10.0 * igrf.whole.Rms_rad());
  EXPECT_GT(dipole.sunlit.Rms_rad(), igrf.sunlit.Rms_rad());
  EXPECT_GT(dipole.eclipse.Rms_rad(), igrf.eclipse.Rms_rad());
  EXPECT_LT(igrf.whole.Rms_rad(), 1.0 * kDegToRad);
}

TEST(DeterminationLoop, BadKeysNameTheKeyAndRule) {
  const auto message = [](std::vector<std::string> sets) {
    try {
      LoadScenarioConfig(kPaperConfig, sets);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto has = [](const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; };
  EXPECT_TRUE(has(message({"sensors.gyro={arw_deg_per_sqrt_h: -1}"}), "sensors.gyro.arw_deg_per_sqrt_h = -1: must be within [0, 100]"));
  EXPECT_TRUE(has(message({"sensors.gyro={sample_period_s: 0.7}"}), "sensors.gyro.sample_period_s"));
  EXPECT_TRUE(has(message({"sensors.gyro={sample_period_s: 0.7}"}), "whole multiple of the control period"));
  EXPECT_TRUE(has(message({"sensors.sun_sensor={type: coarse, fov_deg: 95}"}), "sensors.sun_sensor.fov_deg = 95"));
  EXPECT_TRUE(has(message({"sensors.sun_sensor={type: coarse, noise_deg: 0.1}"}), "type: fine"));
  EXPECT_TRUE(has(message({"sensors.sun_sensor={heads: [{normal: [1, 0, 0]}, {normal: [0, 1, 0]}]}"}),
                  "sensors.sun_sensor.heads"));
  EXPECT_TRUE(has(message({"sensors.sun_sensor={heads: [{normal: [1, 0, 0]}, {normal: [0, 1, 0]}, {normal: [0, 0, 0]}]}"}),
                  "heads[2].normal"));
  EXPECT_TRUE(has(message({"sensors.attitude.estimator=kalman"}), "sensors.attitude.estimator"));
  EXPECT_TRUE(has(message({"sensors.attitude={estimator: triad}"}), "configure sensors.sun_sensor"));
  EXPECT_TRUE(has(message({"sensors.attitude={estimator: mekf, noise_deg: 1}"}), "estimator: truth_plus_noise"));
  EXPECT_TRUE(has(message({"sensors.attitude={estimator: mekf, magnetometer_sigma_deg: from_noise}"}),
                  "from_noise needs sensors.magnetometer.noise_nT > 0"));
  EXPECT_TRUE(has(message({"sensors.attitude={estimator: mekf, initial_attitude_sigma_deg: 0}"}),
                  "sensors.attitude.initial_attitude_sigma_deg = 0"));
  // The CLI exits 2 with the key in its message and writes nothing.
  const magsim_test::TempDir dir;
  const auto r = magsim_test::RunMagsim("run " + magsim_test::ShellQuote(kPaperConfig) +
                                            " --set 'sensors.gyro={rrw_deg_per_h_1p5: 2e6}' --output " +
                                            magsim_test::ShellQuote(dir.File("out")),
                                        dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "sensors.gyro.rrw_deg_per_h_1p5")) << r.err;
}

}  // namespace
}  // namespace magsim
