// Tests of the on-board-model grid studies `degree_penalty` and `determination_vs_model`
// (sim/studies/model_grid.hpp) on tiny grids of their shipped configurations (--set shrinks them).
// Each test names its truth source.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/config/scenario_config.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/outputs/run_outputs.hpp"
#include "sim/studies/study_command.hpp"
#include "tests/support/test_support.hpp"

namespace {

using magsim_test::ReadText;
using magsim_test::ShellQuote;
using magsim_test::TempDir;
using Row = std::map<std::string, std::string>;

const std::string kSource = MAGSIM_SOURCE_DIR;
const std::string kPaper = kSource + "/configs/paper_maneuver.yaml";
const std::string kMekf = kSource + "/configs/determination_mekf.yaml";
const std::string kPenaltyConfig = kSource + "/configs/studies/degree_penalty.yaml";
const std::string kDeterminationConfig = kSource + "/configs/studies/determination_vs_model.yaml";

// 300 s of the paper maneuver at 45°, two RAANs, two start points: 4 runs of 5 loops.
std::vector<std::string> TinyPenalty() {
  return {"scenario=" + kPaper, "duration_s=300", "epochs=[2016-01-01T00:00:00Z]", "inclination_deg=[45]",
          "raan_deg=[0, 90]", "arg_latitude_deg=[0, 180]", "degrees={from: 11, to: 13, step: 1}",
          "named_models=[dipole]"};
}

// 600 s of the MEKF scenario at one orbit, both sensor sets, two seeds: 4 runs of 5 loops.
std::vector<std::string> TinyDetermination() {
  return {"scenario=" + kMekf, "duration_s=600", "epochs=[2016-01-01T00:00:00Z]", "inclination_deg=[60]",
          "raan_deg=[281]", "seeds=2", "degrees={from: 1, to: 13, step: 12}", "named_models=[dipole]",
          "accuracy_deg=[5, 0.5]"};
}

std::vector<Row> ReadRows(const std::string& path) { return magsim_test::CsvRows(path); }

std::vector<Row> RowsOf(const std::vector<Row>& rows, const std::string& model) {
  std::vector<Row> out;
  for (const Row& r : rows) {
    if (r.at("model") == model) out.push_back(r);
  }
  return out;
}

// Quantile by linear interpolation between order statistics at q·(n − 1) (Hyndman & Fan type 7,
// numpy's default), written here independently of the study's statistics.
double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double h = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Truth: the project's input contract (docs/studies.md) — a bad key names file:line:column, the key
// and the rule, the exit status is 2 and nothing is written, not even the output directory.
TEST(ModelGridStudies, BadKeysAreLocatedAndWriteNothing) {
  const TempDir dir;
  const std::string out = dir.File("out");
  struct Case {
    std::string yaml;
    std::string message;
  };
  const std::string dp = "study: degree_penalty\nscenario: " + kPaper + "\n";
  const std::string dv = "study: determination_vs_model\nscenario: " + kMekf + "\n";
  const std::vector<Case> cases = {
      {dp + "inclination_deg: [45, 200]\n", ":3:18: inclination_deg = [45, 200]: every value must be within [0, 180]"},
      {dp + "raan_deg: []\n", ":3:11: raan_deg = []: needs at least one RAAN"},
      {dp + "arg_latitude_deg: [x]\n", ":3:19: arg_latitude_deg = [x]: must be a list of finite numbers"},
      {dp + "epochs: [2016-13-01]\n", ":3:9: epochs = [2016-13-01]: every entry must be a UTC ISO-8601 time"},
      {dp + "epochs: [2030-01-01T00:00:00Z]\n", ":3:9: epochs = [2030-01-01T00:00:00Z]: the scenario with epoch=2030-01-01T00:00:00Z"},
      {dp + "degrees: {from: 1, to: 14, step: 1}\n", ":3:10: degrees = {from: 1, to: 14, step: 1}: must not exceed the truth file's maximum degree 13"},
      {dp + "degrees: {from: 1.5, to: 2.5, step: 1}\n", ": degrees = {from: 1.5, to: 2.5, step: 1}: values must be integers"},
      {dp + "named_models: [dipole, tripole]\n", ":3:15: named_models = [dipole, tripole]: entries must be simplified_dipole"},
      {dp + "named_models: [dipole, dipole]\n", ":3:15: named_models = [dipole, dipole]: entries must be unique"},
      {dp + "model: IGRF99\n", ":3:8: model = IGRF99: model \"IGRF99\": no coefficient file found"},
      {dp + "model: \"a b\"\n", ":3:8: model = a b: must be a model name or path"},
      {dp + "seeds: 0\n", ":3:8: seeds = 0: must be an integer within [1, 1000]"},
      {dp + "duration_s: -1\n", ":3:13: duration_s = -1: must be within [0, 1e+07]"},
      {dp + "sensor_sets: [gyro_magnetometer]\n", ":3:1: sensor_sets: unknown key"},
      {dv + "sensor_sets: [gyro]\n", ":3:14: sensor_sets = [gyro]: entries must be gyro_magnetometer or gyro_magnetometer_sun"},
      {dv + "accuracy_deg: [1, 0]\n", ":3:15: accuracy_deg = [1, 0]: every value must be within [1e-06, 180]"},
      {dv + "required_fraction: 0\n", ":3:20: required_fraction = 0: must be within (0, 1]"},
      {"study: determination_vs_model\nscenario: " + kPaper + "\n", ":2:11: scenario = " + kPaper + ": must determine its attitude from vectors"},
  };
  for (const Case& c : cases) {
    const std::string yaml = dir.Write("bad.yaml", c.yaml);
    const magsim_test::CommandResult r = magsim_test::RunMagsim("study " + ShellQuote(yaml) + " --output " + ShellQuote(out), dir);
    EXPECT_EQ(r.exit_code, 2) << c.yaml << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected: " << c.message << "\nstderr: " << r.err;
    EXPECT_NE(r.err.find(yaml + ":"), std::string::npos) << r.err;  // the file is named
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.yaml;
  }
}

// Truths (invariants of the definitions): the reference loop's penalty against itself is exactly 0;
// with IGRF-12 (maximum degree 13) as the truth, the degree-13 loop flies the reference's own
// coefficients and equals it bit for bit. And (independent run) a grid point's loops equal a plain
// RunClosedLoop of the scenario at that point with just the dipole and reference loops, configured
// through `--set` strings instead of the study's struct edits (loops share only the truth).
TEST(ModelGridStudies, DegreePenaltyInvariantsAndADirectRun) {
  const TempDir dir;
  magsim::RunStudy(kPenaltyConfig, TinyPenalty(), dir.File("out"), 2);
  const std::vector<Row> runs = ReadRows(dir.File("out/degree_penalty_runs.csv"));
  ASSERT_EQ(runs.size(), 4u * 5u);  // 4 grid points × (dipole, degree 11, 12, 13, reference)
  const std::vector<Row> reference = RowsOf(runs, "reference"), degree13 = RowsOf(runs, "degree_13");
  ASSERT_EQ(reference.size(), 4u);
  for (std::size_t p = 0; p < reference.size(); ++p) {
    EXPECT_EQ(reference[p].at("status"), "ok");
    EXPECT_EQ(reference[p].at("penalty_roll_yaw_percent"), "0");
    EXPECT_EQ(reference[p].at("degree"), "13");
    for (const char* c : {"effort_roll_yaw_Nms", "dipole_effort_Am2s", "max_final_error_deg", "settle_time_s",
                          "settling_time_s", "penalty_roll_yaw_percent", "penalty_dipole_effort_percent"}) {
      EXPECT_EQ(degree13[p].at(c), reference[p].at(c)) << c;
    }
  }
  // The degree-12 loop is a different model: its effort differs from the reference somewhere.
  bool differs = false;
  for (const Row& r : RowsOf(runs, "degree_12")) differs |= r.at("penalty_roll_yaw_percent") != "0";
  EXPECT_TRUE(differs);

  // A direct run of the second grid point (RAAN 0, start at u = 180°).
  const Row& point = runs.at(5);
  ASSERT_EQ(point.at("raan_deg"), "0");
  ASSERT_EQ(point.at("arg_latitude_deg"), "180");
  magsim::ScenarioConfig c = magsim::LoadScenarioConfig(
      kPaper, {"duration_s=300", "epoch=2016-01-01T00:00:00Z", "orbit.sun_synchronous=false", "orbit.inclination_deg=45",
               "orbit.raan_deg=0", "orbit.arg_latitude_deg=180", "penalty.reference=reference",
               "loops=[{name: dipole, actuation: allocation, model: {model: IGRF12, kind: dipole}}, "
               "{name: reference, actuation: allocation, model: {model: IGRF12, kind: reference}}]"});
  const magsim::RunSummary s = magsim::RunClosedLoop(c);
  const Row& dipole = runs.at(5);
  ASSERT_EQ(dipole.at("model"), "dipole");
  const magsim::LoopMetrics& d = s.loops.at(0);
  EXPECT_EQ(std::stod(dipole.at("effort_roll_yaw_Nms")), d.effort_applied_Nms.x() + d.effort_applied_Nms.z());
  EXPECT_EQ(std::stod(dipole.at("dipole_effort_Am2s")), d.dipole_effort_Am2s);
  EXPECT_EQ(std::stod(dipole.at("penalty_roll_yaw_percent")), magsim::ComputePenalty(s, "dipole", "reference").roll_yaw);
  EXPECT_EQ(std::stod(runs.at(9).at("effort_roll_yaw_Nms")),
            s.loops.at(1).effort_applied_Nms.x() + s.loops.at(1).effort_applied_Nms.z());
}

// Truth (independent recomputation): the per-model statistics of degree_penalty.csv are the type-7
// quantiles (computed here) of the per-run penalties in degree_penalty_runs.csv, the not-converged
// fraction is the share of runs not converged, and the thread count changes no file.
TEST(ModelGridStudies, DegreePenaltyStatisticsFromItsRuns) {
  const TempDir dir;
  magsim::RunStudy(kPenaltyConfig, TinyPenalty(), dir.File("t1"), 1);
  magsim::RunStudy(kPenaltyConfig, TinyPenalty(), dir.File("t2"), 2);
  for (const char* f : {"degree_penalty_runs.csv", "degree_penalty.csv"}) {
    EXPECT_EQ(ReadText(dir.File(std::string("t1/") + f)), ReadText(dir.File(std::string("t2/") + f))) << f;
  }
  const std::vector<Row> runs = ReadRows(dir.File("t1/degree_penalty_runs.csv"));
  const std::vector<Row> table = ReadRows(dir.File("t1/degree_penalty.csv"));
  ASSERT_EQ(table.size(), 2u * 5u);  // (all, 45) × models
  for (const Row& t : table) {
    std::vector<double> penalties;
    double not_converged = 0;
    const std::vector<Row> rows = RowsOf(runs, t.at("model"));
    for (const Row& r : rows) {
      if (!r.at("penalty_roll_yaw_percent").empty()) penalties.push_back(std::stod(r.at("penalty_roll_yaw_percent")));
      not_converged += r.at("converged") != "true";
    }
    ASSERT_EQ(std::to_string(penalties.size()), t.at("with_penalty"));
    ASSERT_FALSE(penalties.empty());
    const double scale = 1e-12 * (1.0 + std::fabs(Quantile(penalties, 0.95)));
    EXPECT_NEAR(std::stod(t.at("penalty_median_percent")), Quantile(penalties, 0.5), scale) << t.at("model");
    EXPECT_NEAR(std::stod(t.at("penalty_p25_percent")), Quantile(penalties, 0.25), scale) << t.at("model");
    EXPECT_NEAR(std::stod(t.at("penalty_p75_percent")), Quantile(penalties, 0.75), scale) << t.at("model");
    EXPECT_NEAR(std::stod(t.at("penalty_p5_percent")), Quantile(penalties, 0.05), scale) << t.at("model");
    EXPECT_NEAR(std::stod(t.at("penalty_p95_percent")), Quantile(penalties, 0.95), scale) << t.at("model");
    EXPECT_DOUBLE_EQ(std::stod(t.at("not_converged_fraction")), not_converged / static_cast<double>(rows.size()));
  }
}

// Truths: (invariant) the degree-13 loop references IGRF-12 degree 13 = the truth in its MEKF and
// allocation, so it equals the reference loop bit for bit, determination error included; (closed
// form, the sensor sets' definition) without the sun sensor the run never computes the Sun, so no
// sample is in eclipse and the eclipse RMS is empty, while with it the noon–midnight orbit of
// configs/determination_mekf.yaml (RAAN 281° ≈ the Sun's right ascension) is sunlit at its start;
// (geometry) β = asin(n̂·ŝ) is one value per orbit and epoch, shared by every row of the point;
// (independent recomputation) degree_for_accuracy.csv's lowest degree is recomputed from the runs.
TEST(ModelGridStudies, DeterminationInvariants) {
  const TempDir dir;
  magsim::RunStudy(kDeterminationConfig, TinyDetermination(), dir.File("out"), 2);
  const std::vector<Row> runs = ReadRows(dir.File("out/determination_runs.csv"));
  ASSERT_EQ(runs.size(), 2u * 2u * 4u);  // sensor sets × seeds × (dipole, degree 1, 13, reference)
  const std::vector<Row> reference = RowsOf(runs, "reference"), degree13 = RowsOf(runs, "degree_13");
  const std::vector<Row> dipole = RowsOf(runs, "dipole"), degree1 = RowsOf(runs, "degree_1");
  for (std::size_t p = 0; p < reference.size(); ++p) {
    for (const char* c : {"determination_rms_deg", "determination_max_deg", "nees_in_band_fraction",
                          "max_final_error_deg", "effort_roll_yaw_Nms"}) {
      EXPECT_EQ(degree13[p].at(c), reference[p].at(c)) << c;
      EXPECT_EQ(dipole[p].at(c), degree1[p].at(c)) << c;  // dipole ≡ degree-1 truncation
    }
    EXPECT_EQ(reference[p].at("penalty_roll_yaw_percent"), "0");
    EXPECT_EQ(reference[p].at("beta_deg"), dipole[p].at("beta_deg"));
    if (reference[p].at("sensors") == "gyro_magnetometer") {
      EXPECT_EQ(reference[p].at("eclipse_sample_fraction"), "0");
      EXPECT_EQ(reference[p].at("determination_eclipse_rms_deg"), "");
    } else {
      EXPECT_FALSE(reference[p].at("determination_sunlit_rms_deg").empty());
    }
    // The dipole reference vector is degrees off the truth's direction: its determination is worse.
    EXPECT_GT(std::stod(degree1[p].at("determination_rms_deg")), std::stod(reference[p].at("determination_rms_deg")));
  }
  // Different seeds: different noise.
  EXPECT_NE(reference[0].at("determination_rms_deg"), reference[1].at("determination_rms_deg"));

  const std::vector<Row> choice = ReadRows(dir.File("out/degree_for_accuracy.csv"));
  ASSERT_EQ(choice.size(), 2u * 2u);
  for (const Row& c : choice) {
    const double x = std::stod(c.at("accuracy_deg"));
    std::string expected;
    for (const char* model : {"degree_1", "degree_13"}) {
      int meets = 0, n = 0;
      for (const Row& r : RowsOf(runs, model)) {
        if (r.at("sensors") != c.at("sensors")) continue;
        ++n;
        meets += r.at("status") == "ok" && std::stod(r.at("determination_rms_deg")) <= x;
      }
      if (expected.empty() && meets >= 0.95 * n) expected = std::string(model).substr(7);  // "degree_N" → N
    }
    EXPECT_EQ(c.at("determination_degree"), expected) << c.at("sensors") << " " << x;
  }
}

}  // namespace
