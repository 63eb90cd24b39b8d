// magsim mc: determinism across threads and shards, merge, resume after kill -9, failing runs, that
// dispersed keys reach the simulation, spec validation, and the summary statistics.
// Truth sources: the documented contract of docs/montecarlo.md (byte-identical rows whatever the
// threads/shards/resume point; errors name file:line:col and the key path), the logged initial
// state of the simulation itself, and Hyndman & Fan (1996) definition 7 for quantiles.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "core/input_error.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/io/general_format.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/montecarlo/campaign.hpp"
#include "sim/montecarlo/campaign_spec.hpp"
#include "sim/montecarlo/merge.hpp"
#include "sim/montecarlo/run_row.hpp"
#include "sim/montecarlo/sampling.hpp"
#include "sim/montecarlo/statistics.hpp"
#include "tests/support/test_support.hpp"

namespace magsim::mc {
namespace {

namespace fs = std::filesystem;
const std::string kPaperConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class MonteCarlo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("magsim_mc_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A campaign file with a short maneuver (200 s keeps each run ~1 ms) and every kind of dispersion.
  std::string WriteSpec(const std::string& dispersions, int runs = 12, const std::string& extra_set = "") {
    const fs::path p = dir_ / "mc.yaml";
    std::ofstream(p) << "base: " << kPaperConfig << "\n"
                     << "runs: " << runs << "\n"
                     << "seed: 7\n"
                     << "set: [duration_s=200" << extra_set << "]\n"
                     << "dispersions:\n"
                     << dispersions;
    return p.string();
  }
  const std::string kAllKinds =
      "  - name: inclination\n"
      "    grid:\n"
      "      - {label: sso, set: {orbit.sun_synchronous: true}}\n"
      "      - {label: i45, set: {orbit.sun_synchronous: false, orbit.inclination_deg: 45}}\n"
      "  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}\n"
      "  - {key: orbit.arg_latitude_deg, uniform: {min: 0, max: 360}}\n"
      "  - {key: epoch, date_uniform: {from: 2015-01-01, to: 2019-12-31}}\n"
      "  - {key: spacecraft.inertia_scale, normal: {mean: 1, std: 0.1, min: 0.8, max: 1.2}}\n"
      "  - {key: spacecraft.initial_attitude_deg, normal: {mean: 0, std: 1, size: 3}}\n"
      "  - {key: allocation.method, choice: [eq24, least_squares]}\n";

  // Runs the campaign into DIR/run, opens its runs.csv in `in` and returns the header's names.
  std::vector<std::string> RunAndOpenRows(const CampaignSpec& spec, std::ifstream& in) {
    RunCampaign(spec, Options("run"));
    in.open(dir_ / "run" / "runs.csv");
    std::string line;
    std::getline(in, line);
    return SplitCsvLine(line);
  }

  CampaignOptions Options(const std::string& name, int threads = 1) {
    CampaignOptions o;
    o.output_dir = (dir_ / name).string();
    o.threads = threads;
    o.progress = false;
    return o;
  }

  fs::path dir_;
};

// Contract: the sensor noise draws from streams seeded by the run's own seed, so a
// campaign with noisy sensors is byte-identical for 1 and 2 threads, and the noise differs between
// runs (each run's efforts differ from the others').
TEST_F(MonteCarlo, SensorNoiseIsIdenticalAcrossThreadCounts) {
  const CampaignSpec spec = LoadCampaignSpec(WriteSpec(
      "  - {key: orbit.raan_deg, choice: [0]}\n", 4,
      ",sensors.magnetometer.noise_nT=300,sensors.attitude.noise_deg=0.1,"
      "\"loops=[{name: dipole, actuation: allocation, model: {model: IGRF12, kind: dipole}},"
      "{name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}},"
      "{name: mag, actuation: allocation, field: magnetometer}]\""));
  RunCampaign(spec, Options("t1", 1));
  RunCampaign(spec, Options("t2", 2));
  EXPECT_EQ(ReadFile(dir_ / "t1" / "runs.csv"), ReadFile(dir_ / "t2" / "runs.csv"));
  // Same dispersion value (RAAN 0) in every run: only the noise seed differs, so the rows differ.
  std::istringstream rows(ReadFile(dir_ / "t1" / "runs.csv"));
  std::string header, a, b;
  std::getline(rows, header);
  std::getline(rows, a);
  std::getline(rows, b);
  EXPECT_NE(a.substr(a.find(",ok,") + 1), b.substr(b.find(",ok,") + 1));
}

// Contract: rows depend only on (seed, run index), so 1 and 2 threads give byte-identical files.
TEST_F(MonteCarlo, ThreadCountDoesNotChangeAnyOutputByte) {
  const CampaignSpec spec = LoadCampaignSpec(WriteSpec(kAllKinds));
  RunCampaign(spec, Options("t1", 1));
  RunCampaign(spec, Options("t2", 2));
  for (const char* f : {"runs.csv", "summary.json", "histogram.csv"}) {
    EXPECT_EQ(ReadFile(dir_ / "t1" / f), ReadFile(dir_ / "t2" / f)) << f;
  }
  // Every run has a row with its own seed, and the sampled text is in it.
  const std::string csv = ReadFile(dir_ / "t1" / "runs.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  EXPECT_NE(csv.find("\n0," + std::to_string(RunSeed(7, 0)) + ",sso,"), std::string::npos);
  EXPECT_NE(csv.find("\n1," + std::to_string(RunSeed(7, 1)) + ",i45,"), std::string::npos);
}

// Contract: shards are a partition; merging them gives exactly the single-process files.
TEST_F(MonteCarlo, MergedShardsEqualTheSingleRun) {
  const CampaignSpec spec = LoadCampaignSpec(WriteSpec(kAllKinds));
  RunCampaign(spec, Options("single", 2));
  std::vector<std::string> shards;
  for (int k = 0; k < 3; ++k) {
    CampaignOptions o = Options("shard" + std::to_string(k));
    o.shard = {k, 3};
    RunCampaign(spec, o);
    shards.push_back(o.output_dir);
  }
  const std::string shard0 = ReadFile(dir_ / "shard0" / "runs.csv");
  EXPECT_EQ(std::count(shard0.begin(), shard0.end(), '\n'), 1 + 4);  // runs 0, 3, 6, 9
  MergeCampaigns(shards, (dir_ / "merged").string());
  for (const char* f : {"runs.csv", "summary.json", "histogram.csv"}) {
    EXPECT_EQ(ReadFile(dir_ / "single" / f), ReadFile(dir_ / "merged" / f)) << f;
  }
  // An incomplete set of shards is refused, naming the first missing run.
  try {
    MergeCampaigns({shards[0], shards[2]}, (dir_ / "partial").string());
    FAIL() << "merge of 2 of 3 shards accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("8 of 12 runs (first missing: run 1)"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "partial" / "runs.csv"));
}

// Contract: kill -9 at any moment, then --resume, gives the uninterrupted rows, redoing no finished
// run (the journal holds each run exactly once and its pre-crash lines are kept byte for byte) and
// discarding a torn last line.
TEST_F(MonteCarlo, ResumeAfterKillNineFinishesWithTheSameRows) {
  const CampaignSpec spec = LoadCampaignSpec(WriteSpec(kAllKinds, 60, ", duration_s=3000"));
  RunCampaign(spec, Options("reference", 2));

  const CampaignOptions o = Options("crashed", 2);
  const fs::path journal = fs::path(o.output_dir) / "journal.txt";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    RunCampaign(spec, o);
    std::_Exit(0);
  }
  const auto line_count = [&] {
    const std::string j = ReadFile(journal);
    return std::count(j.begin(), j.end(), '\n');
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (line_count() < 2 + 10 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign finished before it could be killed";
  const std::string before = ReadFile(journal);
  const long long done_before = std::count(before.begin(), before.end(), '\n') - 2;
  ASSERT_LT(done_before, 60);
  EXPECT_FALSE(fs::exists(fs::path(o.output_dir) / "runs.csv"));  // outputs appear only at the end
  // A write torn by the kill: part of a row, no newline.
  std::ofstream(journal, std::ios::app) << "59,123,sso,17.5";

  CampaignOptions r = o;
  r.resume = true;
  RunCampaign(spec, r);
  EXPECT_EQ(ReadFile(dir_ / "reference" / "runs.csv"), ReadFile(fs::path(o.output_dir) / "runs.csv"));
  EXPECT_EQ(ReadFile(dir_ / "reference" / "summary.json"), ReadFile(fs::path(o.output_dir) / "summary.json"));
  const std::string after = ReadFile(journal);
  const std::string complete_before = before.substr(0, before.rfind('\n') + 1);
  EXPECT_EQ(after.substr(0, complete_before.size()), complete_before);  // finished runs kept, not redone
  EXPECT_EQ(std::count(after.begin(), after.end(), '\n'), 2 + 60);      // every run exactly once

  // Without --resume an existing journal is never overwritten.
  EXPECT_THROW(RunCampaign(spec, o), InputError);
}

// A damaged line that is not the last one is not a torn write: resuming refuses it.
TEST_F(MonteCarlo, DamagedJournalLineInTheMiddleIsAnError) {
  const CampaignSpec spec = LoadCampaignSpec(WriteSpec(kAllKinds, 4));
  CampaignOptions o = Options("run");
  RunCampaign(spec, o);
  const fs::path journal = fs::path(o.output_dir) / "journal.txt";
  std::string text = ReadFile(journal);
  const std::size_t third_line = text.find('\n', text.find('\n') + 1) + 1;
  text[third_line + 3] = text[third_line + 3] == '9' ? '8' : '9';  // flip a digit of run 0's seed
  std::ofstream(journal, std::ios::binary | std::ios::trunc) << text;
  o.resume = true;
  try {
    RunCampaign(spec, o);
    FAIL() << "damaged journal accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("journal.txt:3: damaged journal line"), std::string::npos) << e.what();
  }
}

// A run whose scenario throws (epoch outside IGRF-12's validity) is a row with status "error" and
// its message; the other runs go on and the statistics exclude it, saying so.
TEST_F(MonteCarlo, FailingRunIsRecordedAndTheCampaignGoesOn) {
  const CampaignSpec spec = LoadCampaignSpec(
      WriteSpec("  - {key: epoch, grid: [2016-01-01T00:00:00Z, 2031-01-01T00:00:00Z]}\n", 6));
  RunCampaign(spec, Options("run"));
  std::ifstream in(dir_ / "run" / "runs.csv");
  std::string line;
  std::getline(in, line);
  int errors = 0, ok = 0;
  while (std::getline(in, line)) {
    const auto f = SplitCsvLine(line);
    if (RowIndex(line) % 2 == 1) {
      EXPECT_EQ(f[f.size() - 2], "error");
      EXPECT_NE(f.back().find("2031"), std::string::npos) << f.back();
      ++errors;
    } else {
      EXPECT_EQ(f[f.size() - 2], "ok");
      ++ok;
    }
  }
  EXPECT_EQ(errors, 3);
  EXPECT_EQ(ok, 3);
  const std::string summary = ReadFile(dir_ / "run" / "summary.json");
  EXPECT_NE(summary.find("\"error\": 3"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"included\": 3"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"error_runs\": 3"), std::string::npos) << summary;
}

// Truth: the simulation's own log. The initial attitude and epoch the simulation used (its logged
// t = 0 sample, and the field there) are the dispersed values of the row, not just CSV text.
TEST_F(MonteCarlo, DispersedValuesReachTheSimulation) {
  const CampaignSpec spec = LoadCampaignSpec(WriteSpec(
      "  - {key: spacecraft.initial_attitude_deg, uniform: {min: -20, max: 20, size: 3}}\n"
      "  - {key: orbit.inclination_deg, uniform: {min: 10, max: 80}}\n",
      3, ", orbit.sun_synchronous=false"));
  CampaignOptions o = Options("run");
  o.log_runs = {2};
  RunCampaign(spec, o);
  std::ifstream in(dir_ / "run" / "runs.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> row;
  while (std::getline(in, line)) {
    if (RowIndex(line) == 2) row = SplitCsvLine(line);
  }
  ASSERT_FALSE(row.empty());
  // Columns: index, seed, attitude "[r, p, y]", inclination draw, resolved inclination_deg, ...
  std::array<double, 3> attitude_deg{};
  ASSERT_EQ(std::sscanf(row[2].c_str(), "[%lf, %lf, %lf]", &attitude_deg[0], &attitude_deg[1], &attitude_deg[2]), 3);
  EXPECT_EQ(row[3], row[4]);  // the scenario resolved the drawn inclination exactly
  std::ifstream log(dir_ / "run" / "logs" / "run_2" / "ideal.csv");
  ASSERT_TRUE(log.good()) << "per-run log of the selected run missing";
  std::getline(log, line);
  std::getline(log, line);
  double t_s = -1, roll = 0, pitch = 0, yaw = 0;
  ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t_s, &roll, &pitch, &yaw), 4);
  EXPECT_EQ(t_s, 0.0);
  const double kTolLog_deg = 1e-6;  // the log prints 9 significant digits of values up to 20°
  EXPECT_NEAR(roll, attitude_deg[0], kTolLog_deg);
  EXPECT_NEAR(pitch, attitude_deg[1], kTolLog_deg);
  EXPECT_NEAR(yaw, attitude_deg[2], kTolLog_deg);
  EXPECT_GT(std::fabs(roll) + std::fabs(pitch) + std::fabs(yaw), 1.0);  // really dispersed, not 0
  EXPECT_FALSE(fs::exists(dir_ / "run" / "logs" / "run_1"));           // logs only where asked
}

// Bad specs fail at load time with file:line:col, the key path, the value as the scenario reader
// quotes it (a map in flow style) and the rule.
TEST_F(MonteCarlo, BadDispersionSpecsAreRejectedWithTheKeyPath) {
  const auto message = [&](const std::string& dispersions, const std::vector<std::string>& sets = {}) {
    try {
      LoadCampaignSpec(WriteSpec(dispersions), sets);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  const std::string file = (dir_ / "mc.yaml").string();
  EXPECT_EQ(message("  - {key: orbit.raan_deg, uniform: {min: 0, maxx: 360}}\n"),
            file + ":6:45: dispersions[0].uniform.maxx = 360: unknown key (allowed: max, min, size)");
  EXPECT_EQ(message("  - {key: orbit.raan_deg, uniform: {min: 10, max: 10}}\n"),
            file + ":6:51: dispersions[0].uniform.max = 10: must be finite and > min");
  EXPECT_EQ(message("  - {key: orbit.raan_deg, normal: {mean: 0, std: 1, min: 5, max: 9}}\n"),
            file + ":6:35: dispersions[0].normal = {mean: 0, std: 1, min: 5, max: 9}: the truncation [min, max] keeps less than 1 % of the normal "
                   "distribution");
  EXPECT_EQ(message("  - {key: orbit.raan_deg, gaussian: {mean: 0}}\n"),
            file + ":6:27: dispersions[0].gaussian = {mean: 0}: unknown key (allowed: choice, date_uniform, grid, key, "
                   "name, normal, tle_catalog, uniform)");
  EXPECT_EQ(message("  - grid: [{set: {orbit.inclination_deg: 45}}]\n"),
            file + ":6:12: dispersions[0].grid[0] = {set: {orbit.inclination_deg: 45}}: a group of overrides needs a label (it is what runs.csv "
                   "records)");
  // A list as a key of a group's overrides (a fuzzer finding: it was an internal error, exit 3).
  EXPECT_EQ(message("  - grid: [{label: a, set: {[orbit]: 45}}]\n"),
            file + ":6:29: dispersions[0].grid[0].set: key [orbit]: a key must be a plain text name (not a list, a map or a null)");
  // Unknown scenario key and an out-of-range value: the scenario's own message, inside the entry's.
  const std::string unknown = message("  - {key: orbit.raan_degg, uniform: {min: 0, max: 360}}\n");
  EXPECT_EQ(unknown.rfind(file + ":6:5: dispersions[0] (orbit.raan_degg): the scenario rejects", 0), 0u) << unknown;
  EXPECT_NE(unknown.find("orbit.raan_degg"), unknown.rfind("orbit.raan_degg")) << unknown;
  const std::string range = message(
      "  - {key: orbit.inclination_deg, uniform: {min: 0, max: 200}}\n  - {key: orbit.sun_synchronous, choice: [false]}\n");
  EXPECT_NE(range.find("dispersions[0] (orbit.inclination_deg)"), std::string::npos) << range;
  EXPECT_NE(range.find("must be within [0, 180]"), std::string::npos) << range;
  // A --set of a dispersed key is ambiguous.
  EXPECT_EQ(message("  - {key: orbit.raan_deg, uniform: {min: 0, max: 360}}\n", {"orbit.raan_deg=5"}),
            "--set orbit.raan_deg=5: orbit.raan_deg is dispersed by " + file + "; remove one of them");
}

// The CLI exits non-zero on a bad spec and creates no output directory.
TEST_F(MonteCarlo, CliRejectsABadSpecWithoutWritingOutputs) {
  const std::string spec = WriteSpec("  - {key: orbit.raan_deg, uniform: {min: 0}}\n");
  const std::string out = (dir_ / "out").string();
  const std::string cmd = std::string(MAGSIM_BINARY_DIR) + "/sim/magsim mc " + spec + " --output " + out +
                          " 2>" + (dir_ / "err.txt").string();
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(ReadFile(dir_ / "err.txt").find("dispersions[0].uniform.max = (empty): is required"), std::string::npos)
      << ReadFile(dir_ / "err.txt");
  EXPECT_FALSE(fs::exists(out));
}

// Truth: Hyndman & Fan (1996) definition 7 (numpy.quantile default): position q (n − 1).
TEST(MonteCarloStatistics, QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(Quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile(v, 1.0), 4.0);
  const Distribution d = Describe({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(d.mean, 2.5);
  EXPECT_DOUBLE_EQ(d.std_dev, std::sqrt(5.0 / 3.0));  // sample std, n − 1
  EXPECT_EQ(d.min, 1);
  EXPECT_EQ(d.max, 4);
  // Histogram: every value is in exactly one bin or outlier count.
  std::vector<double> many;
  for (int i = 0; i < 1000; ++i) many.push_back(i * i);
  const Histogram h = MakeHistogram(many, 40);
  long long total = h.below + h.above;
  for (long long c : h.counts) total += c;
  EXPECT_EQ(total, 1000);
  EXPECT_EQ(h.below, 10);  // p1 = 9.99² ... values 0..9 lie below
}

// Sampling: the seed is a function of (master seed, index) only, and draws respect their bounds.
TEST(MonteCarloSampling, SeedsAreDistinctAndFixed) {
  EXPECT_EQ(RunSeed(7, 0), RunSeed(7, 0));
  EXPECT_NE(RunSeed(7, 0), RunSeed(7, 1));
  EXPECT_NE(RunSeed(7, 0), RunSeed(8, 0));
}

// Flight modes. Truth: each run flown again directly with RunClosedLoop from the row's own
// draw; the row's <loop>_detumble_time_s must be that run's detumble time (empty when it never
// ended), and summary.json's never_detumbled_fraction the count of empty cells over the runs.
TEST_F(MonteCarlo, DetumbleTimesComeFromTheRunsAndNeverDetumbledIsCounted) {
  const fs::path p = dir_ / "mc_detumble.yaml";
  std::ofstream(p) << "base: " << MAGSIM_SOURCE_DIR << "/configs/cubesat_detumble.yaml\n"
                   << "runs: 4\nseed: 3\nset: [duration_s=9000, output.log_interval_s=0]\n"
                   << "dispersions:\n  - {key: spacecraft.initial_rate_deg_s, uniform: {min: -12, max: 12, size: 3}}\n";
  const CampaignSpec spec = LoadCampaignSpec(p.string());
  RunCampaign(spec, Options("run"));
  std::ifstream in(dir_ / "run" / "runs.csv");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = SplitCsvLine(line);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  ASSERT_LT(column("igrf_detumble_time_s"), header.size());
  int never = 0, rows = 0;
  while (std::getline(in, line)) {
    const auto f = SplitCsvLine(line);
    const RunDraw draw = DrawRun(spec, RowIndex(line));
    const RunSummary direct = RunClosedLoop(LoadScenarioConfig(spec.base_path, draw.overrides));
    for (const LoopMetrics& m : direct.loops) {
      const std::string& cell = f[column(m.name + "_detumble_time_s")];
      if (std::isfinite(m.detumble_time_s)) {
        EXPECT_EQ(std::strtod(cell.c_str(), nullptr), m.detumble_time_s) << m.name << " row " << rows;
      } else {
        EXPECT_EQ(cell, "") << m.name << " row " << rows;
        if (m.name == "igrf") ++never;
      }
    }
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  const std::string summary = ReadFile(dir_ / "run" / "summary.json");
  std::ostringstream expected;
  expected << "\"never_detumbled_fraction\": " << FormatDouble(never / 4.0);
  EXPECT_NE(summary.find("\"detumble_time_s\""), std::string::npos) << summary;
  EXPECT_NE(summary.find(expected.str()), std::string::npos) << expected.str() << "\n" << summary;
}

// The TLE file a campaign flies is part of the campaign's identity. Truth: the fingerprint's
// contract (campaign_spec.hpp: everything that determines the rows): editing the file must change
// the fingerprint, so that --resume and merge refuse rows flown from its old contents; an
// untouched copy must not.
TEST(MonteCarloTle, EditingTheTleFileChangesTheFingerprint) {
  const magsim_test::TempDir dir;
  const std::string configs = std::string(MAGSIM_SOURCE_DIR) + "/configs/";
  for (const char* name : {"mc_tle.yaml", "paper_maneuver.yaml", "leo_sample.tle"}) {
    fs::copy_file(configs + name, dir.path() / name);
  }
  const std::string spec_path = (dir.path() / "mc_tle.yaml").string();
  const std::string before = LoadCampaignSpec(spec_path).fingerprint;
  EXPECT_EQ(LoadCampaignSpec(spec_path).fingerprint, before);  // deterministic
  // A different element set under the same names: the mean motion of DELTA 1 DEB (line 2, columns
  // 53-63) 15.56387291 → 15.56387292, with the checksum digit (column 69) raised by 1 to stay valid.
  std::string tle = magsim_test::ReadText((dir.path() / "leo_sample.tle").string());
  const std::string old_line = "2 06251  58.0579  54.0425 0030035 139.1568 221.1854 15.56387291  6774";
  const std::string new_line = "2 06251  58.0579  54.0425 0030035 139.1568 221.1854 15.56387292  6775";
  ASSERT_NE(tle.find(old_line), std::string::npos);
  tle.replace(tle.find(old_line), old_line.size(), new_line);
  magsim_test::WriteText((dir.path() / "leo_sample.tle").string(), tle);
  EXPECT_NE(LoadCampaignSpec(spec_path).fingerprint, before);
}

}  // namespace
}  // namespace magsim::mc

namespace magsim::mc {
namespace {

// The `set:` block of a campaign that flies the paper maneuver for `duration_s` with three model
// loops named deg1, deg3 and full (the penalty reference), logs off.
std::string ThreeModelLoopsSet(int duration_s) {
  return "set:\n  - duration_s=" + std::to_string(duration_s) +
         "\n  - output.log_interval_s=0\n  - penalty.reference=full\n"
         "  - \"loops=[{name: deg1, actuation: allocation, model: {model: IGRF12, kind: degree, degree: 1}}, "
         "{name: deg3, actuation: allocation, model: {model: IGRF12, kind: degree, degree: 3}}, "
         "{name: full, actuation: allocation, model: {model: IGRF12, kind: reference}}]\"\n";
}

// Loop names are data: a campaign whose three model loops are called deg1, deg3 and full (the
// reference) gets, for each of deg1 and deg3, penalty columns and statistics, and per loop its
// convergence and settle statistics. Truth: each run's penalty cells equal the penalties computed
// from a direct run of the same scenario (RunClosedLoop; 100 (E_loop − E_full)/E_full of its
// applied efforts), and the summary's counts are the rows' own.
TEST_F(MonteCarlo, LoopsWithUserNamesGetPenaltiesAndStatistics) {
  const fs::path p = dir_ / "mc_names.yaml";
  std::ofstream(p) << "base: " << kPaperConfig << "\nruns: 3\nseed: 5\n" << ThreeModelLoopsSet(300)
                   << "dispersions:\n  - {key: spacecraft.inertia_scale, uniform: {min: 0.95, max: 1.05}}\n";
  const CampaignSpec spec = LoadCampaignSpec(p.string());
  std::ifstream in;
  const std::vector<std::string> header = RunAndOpenRows(spec, in);
  std::string line;
  const auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return static_cast<std::size_t>(at - header.begin());
  };
  for (const char* loop : {"deg1", "deg3", "full"}) {
    for (const char* c : {"_settle_time_s", "_time_in_tolerance_fraction", "_peak_dipole_commanded_Am2", "_stopped_at_s"}) {
      column(loop + std::string(c));
    }
  }
  EXPECT_EQ(std::find(header.begin(), header.end(), "full_penalty_roll_pct"), header.end());  // the reference itself
  int rows = 0;
  while (std::getline(in, line)) {
    const auto f = SplitCsvLine(line);
    const RunDraw draw = DrawRun(spec, RowIndex(line));
    const RunSummary direct = RunClosedLoop(LoadScenarioConfig(spec.base_path, draw.overrides));
    ASSERT_EQ(direct.loops.size(), 3u);
    const LoopMetrics& full = direct.loops[2];
    for (std::size_t l = 0; l < 2; ++l) {
      const LoopMetrics& m = direct.loops[l];
      ASSERT_EQ(m.status, "ok");
      const double roll = 100.0 * (m.effort_applied_Nms.x() - full.effort_applied_Nms.x()) / full.effort_applied_Nms.x();
      EXPECT_NEAR(std::strtod(f[column(m.name + "_penalty_roll_pct")].c_str(), nullptr), roll, 1e-9 * std::fabs(roll))
          << m.name;
      EXPECT_EQ(f[column(m.name + "_converged")], m.converged ? "1" : "0");
    }
    // The headline columns are the first compared loop's (deg1 vs full).
    EXPECT_EQ(f[column("penalty_roll_pct")], f[column("deg1_penalty_roll_pct")]);
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  const std::string summary = ReadFile(dir_ / "run" / "summary.json");
  for (const char* key : {"\"deg1\": {", "\"deg3\": {", "\"full\": {", "\"penalty_vs_reference\"", "\"against\": \"full\"",
                          "\"settle_time_s\"", "\"penalty_reference\": \"full\""}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key << "\n" << summary;
  }
  // Both compared loops have their penalty statistics over the 3 runs (all ok): "included": 3 twice.
  std::size_t included = 0;
  for (std::size_t at = summary.find("\"included\": 3"); at != std::string::npos; at = summary.find("\"included\": 3", at + 1)) {
    ++included;
  }
  EXPECT_GE(included, 3u);  // penalties (headline), deg1's and deg3's
  const std::string histogram = ReadFile(dir_ / "run" / "histogram.csv");
  EXPECT_NE(histogram.find("\ndeg3_penalty_roll_pct,"), std::string::npos) << histogram;
}

// Every loop is broken down per group, not only the headline pair. Truth: recounted from runs.csv
// in this test: per grid label, each loop's not-converged count is the rows' own, and the median of
// deg3's roll penalty over a label's two runs is the mean of its two cells (type-7 quantile of two
// values); the groups' counts add up to the campaign's.
TEST_F(MonteCarlo, GroupsBreakDownEveryLoop) {
  const fs::path p = dir_ / "mc_groups.yaml";
  std::ofstream(p) << "base: " << kPaperConfig << "\nruns: 4\nseed: 9\n" << ThreeModelLoopsSet(200)
                   << "dispersions:\n  - {key: spacecraft.inertia_scale, name: inertia, grid: [0.95, 1.05]}\n"
                   << "  - {key: orbit.raan_deg, uniform: {min: 0, max: 10}}\n";
  const CampaignSpec spec = LoadCampaignSpec(p.string());
  std::ifstream in;
  const std::vector<std::string> header = RunAndOpenRows(spec, in);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::map<std::string, std::vector<std::vector<std::string>>> by_label;
  std::string line;
  while (std::getline(in, line)) {
    const auto f = SplitCsvLine(line);
    by_label[f[column("inertia")]].push_back(f);
  }
  ASSERT_EQ(by_label.size(), 2u);
  const YAML::Node summary = YAML::LoadFile((dir_ / "run" / "summary.json").string());
  const YAML::Node groups = summary["groups"]["inertia"];
  for (const char* loop : {"deg1", "deg3", "full"}) {
    long long total = 0;
    for (const auto& [label, rows] : by_label) {
      ASSERT_EQ(rows.size(), 2u) << label;
      const YAML::Node g = groups[label]["loops"][loop];
      ASSERT_TRUE(g.IsMap()) << label << " " << loop;
      long long failed = 0;
      for (const auto& f : rows) failed += f[column(std::string(loop) + "_status")] != "ok" || f[column(std::string(loop) + "_converged")] != "1";
      EXPECT_EQ(g["simulated_runs"].as<long long>(), 2) << label << " " << loop;
      EXPECT_EQ(g["not_converged"].as<long long>(), failed) << label << " " << loop;
      total += g["not_converged"].as<long long>();
      if (std::string(loop) == "deg3") {
        const double a = std::strtod(rows[0][column("deg3_penalty_roll_pct")].c_str(), nullptr);
        const double b = std::strtod(rows[1][column("deg3_penalty_roll_pct")].c_str(), nullptr);
        EXPECT_DOUBLE_EQ(g["penalty_vs_reference"]["roll_pct"]["median"].as<double>(), 0.5 * (a + b)) << label;
        EXPECT_EQ(g["penalty_vs_reference"]["against"].as<std::string>(), "full");
      }
    }
    EXPECT_EQ(total, summary["loops"][loop]["not_converged"].as<long long>()) << loop;
  }
}

}  // namespace
}  // namespace magsim::mc
