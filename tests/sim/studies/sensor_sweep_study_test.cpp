// Tests of the `sensor_sweep` study (sim/studies/sensor_sweep.cpp) on tiny sweeps of the paper
// maneuver (200 s). Each test names its truth source.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/engine/closed_loop.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/studies/study_command.hpp"
#include "tests/support/test_support.hpp"

namespace {

using magsim_test::NonEmptyLines;
using magsim_test::ReadText;
using magsim_test::ShellQuote;
using magsim_test::TempDir;

const std::string kScenario = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";
const std::string kConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/studies/sensor_sweep.yaml";

// A 200 s sweep at the scenario's orbit: magnetometer noise 0 and 100 nT, attitude noise 0 and
// 0.1°, no misalignment, two seeds (8 runs).
std::vector<std::string> TinySweep() {
  return {"scenario=" + kScenario, "duration_s=200", "orbits=[{name: paper}]", "noise_nT=[0, 100]",
          "misalignment_deg=[]", "attitude_noise_deg=[0, 0.1]", "seeds=2"};
}

// sensor_sweep.csv as rows of column name → cell.
std::vector<std::map<std::string, std::string>> ReadRows(const std::string& path) { return magsim_test::CsvRows(path); }

// Truth: the input contract of docs/studies.md and the project's error-message rule — a bad study key names
// file:line:column, the key and the rule, `magsim study` exits with status 2, and nothing is
// written (not even the output directory).
TEST(SensorSweepStudy, BadKeysAreLocatedAndWriteNothing) {
  const TempDir dir;
  const std::string out = dir.File("out");
  struct Case {
    std::string yaml;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"study: sensor_sweep\nnoise: [0, 10]\n", ":2:1: noise: unknown key"},
      {"study: sensor_sweep\nnoise_nT: [0, -5]\n", ":2:11: noise_nT = [0, -5]: every value must be within [0, 1e+05]"},
      {"study: sensor_sweep\nnoise_nT: 30\n", ":2:11: noise_nT = 30: must be a list of numbers"},
      {"study: sensor_sweep\nnoise_nT: [[1], 2]\n", ":2:11: noise_nT = [[1], 2]: must be a list of numbers"},
      {"study: sensor_sweep\nmisalignment_deg: [0, x]\n", ":2:19: misalignment_deg = [0, x]: must be a list of finite numbers (\"x\" is not one)"},
      {"study: sensor_sweep\norbits:\n  - {name: a}\n  - {name: b, inclination_deg: 200}\n",
       ":4:32: orbits[1].inclination_deg = 200: must be within [0, 180]"},
      {"study: sensor_sweep\norbits:\n  - {name: a}\n  - {name: a, inclination_deg: 45}\n", ":4:12: orbits[1].name = a: must be unique"},
      {"study: sensor_sweep\nseeds: 0\n", ":2:8: seeds = 0: must be an integer within [1, 1000]"},
      {"study: sensor_sweep\nmisalignment_pattern: [1, 2, 1]\n", ":2:23: misalignment_pattern = [1, 2, 1]: entries must be within [−1, 1]"},
      {"study: sensor_sweep\nnoise_nT: []\nmisalignment_deg: []\nattitude_noise_deg: []\n", ":2:11: noise_nT = []: noise_nT, misalignment_deg and attitude_noise_deg are all empty: nothing to sweep"},
  };
  for (const Case& c : cases) {
    const std::string yaml = dir.Write("bad.yaml", c.yaml);
    const magsim_test::CommandResult r = magsim_test::RunMagsim("study " + ShellQuote(yaml) + " --output " + ShellQuote(out), dir);
    EXPECT_EQ(r.exit_code, 2) << c.yaml << r.err;
    EXPECT_NE(r.err.find(yaml + c.message), std::string::npos) << "expected: " << yaml << c.message << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.yaml;
  }
  // A scenario without the paper's loops (its dipole loop renamed) is refused at the study's
  // `scenario` key.
  std::string text = ReadText(kScenario);
  text.replace(text.find("{name: dipole,"), 14, "{name: dipole2,");
  const std::string bad_scenario = dir.Write("no_dipole.yaml", text);
  const magsim_test::CommandResult r2 = magsim_test::RunMagsim(
      "study " + ShellQuote(kConfig) + " --set scenario=" + ShellQuote(bad_scenario) + " --output " + ShellQuote(out), dir);
  EXPECT_EQ(r2.exit_code, 2) << r2.err;
  EXPECT_NE(r2.err.find("scenario = " + bad_scenario + ": must have an allocation loop named dipole"), std::string::npos) << r2.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// Truth: the ideal-sensor identity — with an ideal magnetometer and ideal attitude the
// mag loop allocates with exactly the field the igrf loop computes (the truth's own model), so its
// efforts equal igrf's bit for bit and its penalty is exactly 0. Further truths: Eq. 24 with the
// exact field delivers T_c exactly, so igrf's torque-error integral is round-off; magnetometer
// errors reach only the mag loop (the others never read it), while attitude noise reaches every
// loop (the controller uses the estimate); and the penalty columns equal 100 (E − E_igrf)/E_igrf
// recomputed from the effort columns (the definition).
TEST(SensorSweepStudy, IdealSensorRowsReproduceTheIgrfLoop) {
  const TempDir dir;
  magsim::RunStudy(kConfig, TinySweep(), dir.File("out"), 1);
  const auto rows = ReadRows(dir.File("out/sensor_sweep.csv"));
  ASSERT_EQ(rows.size(), 8u);  // (2 noise + 2 attitude values) × 2 seeds
  const auto& ideal = rows[0];
  ASSERT_EQ(ideal.at("swept"), "noise_nT");
  ASSERT_EQ(ideal.at("noise_nT"), "0");
  for (const auto& row : rows) {
    const bool value_zero = row.at("noise_nT") == "0" && row.at("attitude_noise_deg") == "0";
    for (const char* c : {"_effort_roll_Nms", "_effort_yaw_Nms", "_dipole_effort_Am2s", "_max_final_error_deg"}) {
      if (value_zero) {
        EXPECT_EQ(row.at(std::string("mag") + c), row.at(std::string("igrf") + c)) << c;
      }
    }
    if (value_zero) {
      for (const char* c : {"mag_penalty_roll_percent", "mag_penalty_yaw_percent", "mag_penalty_roll_yaw_percent",
                            "mag_penalty_dipole_effort_percent"}) {
        EXPECT_EQ(row.at(c), "0") << c;
      }
      EXPECT_LT(std::stod(row.at("igrf_torque_error_Nms")), 1e-12);
      EXPECT_GT(std::stod(row.at("dipole_torque_error_Nms")), 1e-6);  // the dipole model is not the truth
    }
    if (row.at("swept") == "noise_nT") {
      // The dipole and igrf loops never read the magnetometer: identical to the ideal row.
      for (const char* l : {"dipole", "igrf"}) {
        for (const char* c : {"_effort_roll_Nms", "_effort_yaw_Nms", "_dipole_effort_Am2s", "_torque_error_Nms"}) {
          EXPECT_EQ(row.at(l + std::string(c)), ideal.at(l + std::string(c))) << l << c;
        }
      }
    }
    if (!value_zero) {
      // The swept error reaches the mag loop; attitude noise also reaches the model loops.
      EXPECT_NE(row.at("mag_effort_roll_Nms"), ideal.at("mag_effort_roll_Nms"));
      if (row.at("swept") == "attitude_noise_deg") {
        EXPECT_NE(row.at("igrf_effort_roll_Nms"), ideal.at("igrf_effort_roll_Nms"));
      }
    }
    for (const char* l : {"dipole", "mag"}) {
      const auto E = [&](const std::string& loop) {
        return std::stod(row.at(loop + "_effort_roll_Nms")) + std::stod(row.at(loop + "_effort_yaw_Nms"));
      };
      const double expected = 100.0 * (E(l) - E("igrf")) / E("igrf");
      EXPECT_NEAR(std::stod(row.at(l + std::string("_penalty_roll_yaw_percent"))), expected, 1e-9 * (1.0 + std::fabs(expected)));
    }
  }
  // Different seeds draw different noise: the two 100 nT rows differ.
  EXPECT_EQ(rows[2].at("noise_nT"), "100");
  EXPECT_EQ(rows[3].at("noise_nT"), "100");
  EXPECT_NE(rows[2].at("mag_effort_roll_Nms"), rows[3].at("mag_effort_roll_Nms"));
}

// Truth (independent run, and the loops' independence stated in closed_loop.hpp: each loop has its
// own state and reads only the shared truth): the study's dipole and igrf loops with ideal sensors
// equal those of a plain RunClosedLoop of the unmodified scenario, which also flies the ideal loop and
// no mag loop.
TEST(SensorSweepStudy, ModelLoopsEqualAPlainRunOfTheScenario) {
  const TempDir dir;
  magsim::RunStudy(kConfig, TinySweep(), dir.File("out"), 2);
  const auto rows = ReadRows(dir.File("out/sensor_sweep.csv"));
  const magsim::RunSummary plain = magsim::RunClosedLoop(magsim::LoadScenarioConfig(kScenario, {"duration_s=200"}));
  for (const magsim::LoopMetrics& m : plain.loops) {
    if (m.name != "dipole" && m.name != "igrf") continue;
    EXPECT_EQ(std::stod(rows.at(0).at(m.name + "_effort_roll_Nms")), m.effort_applied_Nms.x()) << m.name;
    EXPECT_EQ(std::stod(rows.at(0).at(m.name + "_effort_yaw_Nms")), m.effort_applied_Nms.z()) << m.name;
    EXPECT_EQ(std::stod(rows.at(0).at(m.name + "_dipole_effort_Am2s")), m.dipole_effort_Am2s) << m.name;
  }
}

// Truth (invariant): every run depends only on its own configuration and seed, and its results are
// stored at its index, so the thread count changes neither the table nor the summary (apart from the
// measured wall time).
TEST(SensorSweepStudy, ByteIdenticalAcrossThreadCounts) {
  const TempDir dir;
  std::vector<std::string> sets = TinySweep();
  sets.push_back("orbits=[{name: paper}, {name: i45, inclination_deg: 45}]");
  sets.push_back("misalignment_deg=[1]");
  sets.push_back("seeds=3");
  const auto summary_without_wall_time = [](const std::string& path) {
    std::string text;
    for (const std::string& line : NonEmptyLines(ReadText(path))) {
      if (line.find("\"wall_time_s\"") == std::string::npos) text += line + "\n";
    }
    return text;
  };
  magsim::RunStudy(kConfig, sets, dir.File("t1"), 1);
  magsim::RunStudy(kConfig, sets, dir.File("t3"), 3);
  const std::string csv1 = ReadText(dir.File("t1/sensor_sweep.csv"));
  EXPECT_EQ(NonEmptyLines(csv1).size(), 1u + 2 * 5 * 3);  // header + orbits × values × seeds
  EXPECT_EQ(csv1, ReadText(dir.File("t3/sensor_sweep.csv")));
  EXPECT_EQ(summary_without_wall_time(dir.File("t1/summary.json")), summary_without_wall_time(dir.File("t3/summary.json")));
}

// Truth: the exit status a shell gives a job killed by SIGINT (128 + 2) and the directory listing:
// the study computes in memory and writes only at the end, so a Ctrl-C in mid-sweep (the full
// default sweep takes several seconds; the signal comes after 1 s) leaves no output directory.
TEST(SensorSweepStudy, InterruptedSweepWritesNothing) {
  const TempDir dir;
  const std::string out = dir.File("new/sweep");
  const magsim_test::CommandResult r =
      magsim_test::RunMagsim("study " + ShellQuote(kConfig) + " --set scenario=" + ShellQuote(kScenario) +
                                 " --threads 2 --output " + ShellQuote(out),
                             dir, "", "timeout --preserve-status -s INT 1");
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.File("new"))) << "the interrupted study left a directory behind";
}

}  // namespace
