// Closed-loop runs: invariants of the three-loop simulation and byte-identical determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/attitude.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/engine/loop_environment.hpp"
#include "environment/shadow.hpp"
#include "environment/sun.hpp"
#include "environment/sun_track.hpp"
#include "tests/support/loop_samples.hpp"
#include "sim/io/general_format.hpp"
#include "sim/outputs/run_writer.hpp"
#include "sim/outputs/run_outputs.hpp"
#include "sim/config/scenario_config.hpp"
#include "tests/support/test_support.hpp"
#include "tests/synthetic_tle.hpp"
#include "orbits/orbit_propagator.hpp"
#include "fieldmodels/frames.hpp"

namespace magsim {
namespace {

namespace fs = std::filesystem;
using magsim_test::ReadText;
const std::string kPaperConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";

ScenarioConfig Short(std::vector<std::string> sets) {
  sets.push_back("duration_s=600");
  return LoadScenarioConfig(kPaperConfig, sets);
}

// Invariant (paper Eq. 24 is the exact inverse of the torque map): when the allocation's model IS the
// truth and nothing saturates or is near-singular, the applied torque equals the commanded torque.
// An equatorial orbit keeps B_y large (the field is mostly along the orbit normal).
TEST(ClosedLoop, AllocationWithTheTrueFieldAppliesTheCommandedTorque) {
  ScenarioConfig c = Short({"orbit.sun_synchronous=false", "orbit.inclination_deg=0", "output.log_interval_s=0.5"});
  double worst = 0.0;
  long long checked = 0;
  const RunSummary s = RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t loop, const magsim_test::LoopSample& x) {
    if (c.loops[loop].name != "igrf" || x.time_s >= c.duration_s) return;
    const double scale = x.T_commanded_B_Nm.norm();
    if (scale == 0.0) return;
    worst = std::max(worst, (x.T_applied_B_Nm - x.T_commanded_B_Nm).norm() / scale);
    ++checked;
  }));
  EXPECT_EQ(s.loops[2].near_singular_steps, 0);
  EXPECT_EQ(checked, c.StepCount());
  EXPECT_LT(worst, 1e-12);  // round-off of m × B with |m|·|B| ≈ |T|
}

// Invariant: a loop whose on-board model equals the truth model is the same computation whichever
// name it has, so with truth = dipole the "dipole" and "igrf"-named loops agree exactly: penalty 0.
TEST(ClosedLoop, IdenticalModelsGiveExactlyZeroPenalty) {
  ScenarioConfig c = Short({"output.log_interval_s=0"});
  c.field.truth = c.loops[1].model;  // truth = IGRF12 dipole
  c.loops[2].model = c.loops[1].model;
  const RunSummary s = RunClosedLoop(c);
  const Penalties p = ComputePenalty(s, "dipole", "igrf");  // this test's own loops
  EXPECT_EQ(p.roll, 0.0);
  EXPECT_EQ(p.yaw, 0.0);
  EXPECT_EQ(p.dipole_energy, 0.0);
}

// Equilibrium: principal axes aligned with O and rotating with it (w_BI_B = (0, −n, 0)) is a
// torque-free relative equilibrium; with a zero command the ideal loop stays there.
TEST(ClosedLoop, ZeroCommandAtEquilibriumStaysPut) {
  // Without the J2 nodal drift O turns exactly about its y axis at the mean motion.
  ScenarioConfig c = Short({"output.log_interval_s=0", "orbit.j2_raan_drift=false"});
  c.commands[0].angles_rad = {0, 0, 0};
  const RunSummary s = RunClosedLoop(c);
  for (double a : s.loops[0].final_attitude_rad) EXPECT_LT(std::fabs(a), 1e-9);
  EXPECT_LT(s.loops[0].effort_applied_Nms.norm(), 1e-12);
}

// The effort integrals are ∫|T| dt with inputs constant over a step: recompute them independently
// from a log written at every step.
TEST(ClosedLoop, EffortIntegralsMatchTheLoggedTorques) {
  ScenarioConfig c = Short({"output.log_interval_s=0.5"});
  std::vector<Eigen::Vector3d> applied(c.loops.size(), Eigen::Vector3d::Zero());
  std::vector<double> dipole(c.loops.size(), 0.0);
  const RunSummary s = RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t loop, const magsim_test::LoopSample& x) {
    if (x.time_s >= c.duration_s) return;  // the final sample has no step after it
    applied[loop] += x.T_applied_B_Nm.cwiseAbs() * c.step_s;
    dipole[loop] += (std::fabs(x.m_B_Am2.x()) + std::fabs(x.m_B_Am2.z())) * c.step_s;
  }));
  for (std::size_t i = 0; i < c.loops.size(); ++i) {
    EXPECT_NEAR((applied[i] - s.loops[i].effort_applied_Nms).norm(), 0.0, 1e-12 * applied[i].norm()) << i;
    EXPECT_NEAR(dipole[i], s.loops[i].dipole_effort_Am2s, 1e-12 * std::max(1.0, dipole[i])) << i;
  }
}

// A loop that blows up (the paper maneuver at RAAN 30°: the dipole loop diverges; at 61de9d7 it
// went non_finite at t = 420 s with its rate near 1e13 °/s) stops as soon as its rate leaves
// metrics.max_rate_deg_s: status rate_bound, stopped_at_s, its final values null in summary.json and
// blank in summary.csv. Invariant: the loops are independent, so the other loops' results equal, bit
// for bit, those of a run without the failing loop.
TEST(ClosedLoop, ABlownUpLoopStopsAtTheRateBoundAndReportsNothingFinal) {
  const ScenarioConfig c = LoadScenarioConfig(kPaperConfig, {"orbit.raan_deg=30", "output.log_interval_s=0"});
  const RunSummary s = RunClosedLoop(c);
  ASSERT_EQ(s.loops.size(), 3u);
  const LoopMetrics& dipole = s.loops[1];
  EXPECT_EQ(dipole.status, "rate_bound");
  EXPECT_GT(dipole.stopped_at_s, 0.0);
  EXPECT_LE(dipole.stopped_at_s, 420.0);
  EXPECT_FALSE(dipole.converged);
  for (double v : dipole.final_attitude_rad) EXPECT_TRUE(std::isnan(v));
  EXPECT_TRUE(std::isnan(dipole.settle_time_s));
  EXPECT_EQ(s.loops[0].status, "ok");
  EXPECT_EQ(s.loops[2].status, "ok");

  ScenarioConfig without = c;
  without.loops.erase(without.loops.begin() + 1);
  const RunSummary w = RunClosedLoop(without);
  const auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };  // NaN: both absent
  for (const auto& [with_index, without_index] : {std::pair<std::size_t, std::size_t>{0, 0}, {2, 1}}) {
    const LoopMetrics& a = s.loops[with_index];
    const LoopMetrics& b = w.loops[without_index];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.final_attitude_rad, b.final_attitude_rad) << a.name;
    EXPECT_EQ(a.effort_applied_Nms, b.effort_applied_Nms) << a.name;
    EXPECT_EQ(a.dipole_energy_A2m4s, b.dipole_energy_A2m4s) << a.name;
    EXPECT_TRUE(same(a.settle_time_s, b.settle_time_s)) << a.name;
    EXPECT_TRUE(same(a.time_in_tolerance_fraction, b.time_in_tolerance_fraction)) << a.name;
    EXPECT_TRUE(same(a.rms_error_after_settle_rad, b.rms_error_after_settle_rad)) << a.name;
    EXPECT_EQ(a.peak_dipole_commanded_Am2, b.peak_dipole_commanded_Am2) << a.name;
    EXPECT_EQ(a.converged, b.converged) << a.name;
  }

  std::ostringstream json, csv;
  WriteSummaryJson(c, s, json);
  WriteSummaryCsv(s, csv);
  const std::string j = json.str();
  const auto dipole_at = j.find("\"name\": \"dipole\"");
  ASSERT_NE(dipole_at, std::string::npos);
  const std::string dipole_json = j.substr(dipole_at, j.find("\"name\": \"igrf\"") - dipole_at);
  for (const std::string& key : std::vector<std::string>{"\"final_attitude_deg\": [null, null, null]", "\"final_error_deg\": [null, null, null]",
                                "\"final_wheel_momentum_Nms\": null", "\"settle_time_s\": null", "\"status\": \"rate_bound\"",
                                "\"stopped_at_s\": " + FormatDouble(dipole.stopped_at_s)}) {
    EXPECT_NE(dipole_json.find(key), std::string::npos) << key << "\n" << dipole_json;
  }
  std::istringstream lines(csv.str());
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("loop,status,converged,final_roll_deg,final_pitch_deg,final_yaw_deg,", 0), 0u) << header;
  while (std::getline(lines, line)) {
    if (line.rfind("dipole,", 0) == 0) {
      EXPECT_EQ(line.rfind("dipole,rate_bound,false,,,,,", 0), 0u) << line;  // final roll, pitch, yaw, settling blank
    }
  }
}

TEST(ClosedLoop, PenaltyDefinition) {
  EXPECT_DOUBLE_EQ(PenaltyPercent(115.0, 100.0), 15.0);
  EXPECT_TRUE(std::isnan(PenaltyPercent(1.0, 0.0)));
}

// Determinism: the same configuration gives byte-identical logs and summary.csv, and summary.json
// identical except its wall_time_s line.
TEST(ClosedLoop, SameConfigGivesByteIdenticalOutputs) {
  const ScenarioConfig c = Short({"output.log_interval_s=5"});
  const magsim_test::TempDir dir;
  const fs::path& base = dir.path();
  RunAndWrite(c, (base / "a").string());
  RunAndWrite(c, (base / "b").string());
  for (const char* f : {"ideal.csv", "dipole.csv", "igrf.csv", "summary.csv"}) {
    const std::string a = ReadText((base / "a" / f).string());
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, ReadText((base / "b" / f).string())) << f;
  }
  auto without_wall_time = [](std::string s) {
    const auto p = s.find("\"wall_time_s\"");
    return s.erase(p, s.find('\n', p) - p);
  };
  EXPECT_EQ(without_wall_time(ReadText((base / "a" / "summary.json").string())),
            without_wall_time(ReadText((base / "b" / "summary.json").string())));
  for (const auto& e : fs::directory_iterator(base / "a")) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "temporary file left: " << e.path();
  }
}

// The CSV logs carry output.log_digits significant digits: 17 reproduce every double exactly, the
// default 9 are within half a unit of the ninth digit (relative 5e-9). Truth: the samples the same
// deterministic run hands to an in-memory sink; the columns compared need no unit conversion.
TEST(ClosedLoop, LogsCarryTheConfiguredDigits) {
  const magsim_test::TempDir dir;
  const fs::path& base = dir.path();
  for (const int digits : {17, 9}) {
    const ScenarioConfig c = Short({"output.log_interval_s=5", "output.log_digits=" + std::to_string(digits)});
    std::vector<magsim_test::LoopSample> expected;
    RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t loop, const magsim_test::LoopSample& x) {
      if (loop == 1) expected.push_back(x);  // the dipole loop
    }));
    RunAndWrite(c, base.string());
    std::istringstream csv(ReadText((base / "dipole.csv").string()));
    std::string line;
    std::getline(csv, line);
    ASSERT_EQ(line + "\n", LoopLogLayout(c).Header());
    std::size_t row = 0;
    for (; std::getline(csv, line); ++row) {
      ASSERT_LT(row, expected.size());
      std::vector<double> cols;
      std::istringstream fields(line);
      for (std::string f; std::getline(fields, f, ',');) cols.push_back(std::strtod(f.c_str(), nullptr));
      ASSERT_EQ(cols.size(), 30u) << line;  // 23 + q_IB (4) + w_BO_B (3)
      const magsim_test::LoopSample& e = expected[row];
      // time_s, Tc_x_Nm (column 7), T_z_Nm (12), m_x_Am2 (13), h_wheel_Nms (16)
      const double truth[] = {e.time_s, e.T_commanded_B_Nm.x(), e.T_applied_B_Nm.z(), e.m_B_Am2.x(),
                              e.wheel_momentum_Nms};
      const double logged[] = {cols[0], cols[7], cols[12], cols[13], cols[16]};
      for (int k = 0; k < 5; ++k) {
        if (digits == 17) {
          EXPECT_EQ(logged[k], truth[k]) << "row " << row << " column " << k;
        } else {
          EXPECT_LE(std::fabs(logged[k] - truth[k]), 5e-9 * std::fabs(truth[k])) << "row " << row << " column " << k;
        }
      }
    }
    EXPECT_EQ(row, expected.size());
  }
}

// The q_IB and w_BO_B columns. Truth: closed forms of the initial conditions. The first row is the
// initial state, so w_BO_B is the configured initial rate, and q_IB is R_IB = R_IO R_OB with R_OB =
// (R1(φ) R2(θ) R3(ψ))ᵀ (docs/conventions.md) and the orbital frame at the ascending node of a circular
// orbit with RAAN 0 written out by hand: position r̂ = x_I, velocity v̂ = (0, cos i, sin i), so
// x_O = v̂, z_O = −r̂, y_O = z_O × x_O = (0, sin i, −cos i) (= −ĥ). Invariant at every row: |q_IB| = 1
// and the Euler columns are the 3-2-1 angles of R_BO = R_BI R_IO with the orbital frame of the same
// instant recomputed from the orbit (the environment's own sample).
TEST(ClosedLoop, LogsCarryTheQuaternionAndTheRateRelativeToTheOrbitFrame) {
  const double roll = 10, pitch = -20, yaw = 30, i = 60 * kDegToRad;
  ScenarioConfig c = Short({"orbit.sun_synchronous=false", "orbit.inclination_deg=60", "orbit.raan_deg=0",
                            "orbit.arg_latitude_deg=0", "orbit.j2_raan_drift=false", "output.log_interval_s=5",
                            "spacecraft.initial_attitude_deg=[10, -20, 30]",
                            "spacecraft.initial_rate_deg_s=[0.1, -0.2, 0.3]"});
  std::vector<magsim_test::LoopSample> rows;
  RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t loop, const magsim_test::LoopSample& x) {
    if (loop == 2) rows.push_back(x);
  }));
  ASSERT_FALSE(rows.empty());
  const auto R1 = [](double a) { return Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitX()).toRotationMatrix(); };
  const auto R2 = [](double a) { return Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitY()).toRotationMatrix(); };
  const auto R3 = [](double a) { return Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); };
  const Eigen::Matrix3d R_BO = R1(roll * kDegToRad) * R2(pitch * kDegToRad) * R3(yaw * kDegToRad);
  Eigen::Matrix3d R_IO;  // columns: x_O, y_O, z_O in I
  R_IO.col(0) = Eigen::Vector3d(0, std::cos(i), std::sin(i));
  R_IO.col(1) = Eigen::Vector3d(0, std::sin(i), -std::cos(i));
  R_IO.col(2) = Eigen::Vector3d(-1, 0, 0);
  const Eigen::Quaterniond q_IB_truth(R_IO * R_BO.transpose());
  EXPECT_EQ(rows[0].time_s, 0.0);
  EXPECT_LT(rows[0].q_IB.angularDistance(q_IB_truth), 1e-12);
  EXPECT_LT((rows[0].w_BO_B_rad_s - Eigen::Vector3d(0.1, -0.2, 0.3) * kDegToRad).norm(), 1e-15);
  LoopEnvironment environment(c);
  long long k = 0;
  for (const magsim_test::LoopSample& x : rows) {
    EXPECT_NEAR(x.q_IB.norm(), 1.0, 1e-12);
    for (const long long row_k = std::llround(x.time_s / c.step_s); k <= row_k; ++k) environment.Update(k, true);
    const Eigen::Matrix3d R = x.q_IB.conjugate().toRotationMatrix() * environment.sample().R_OI.transpose();
    const EulerAngles321 e = Euler321From_R_BO(R);
    EXPECT_NEAR(e.roll_rad, x.attitude_rad[0], 1e-12);
    EXPECT_NEAR(e.pitch_rad, x.attitude_rad[1], 1e-12);
    EXPECT_NEAR(e.yaw_rad, x.attitude_rad[2], 1e-12);
  }
}

// A yaw command across ±180° (the full Euler range of `commands`): from yaw 170° to −170° the short
// way is +20° through 180°, the long way −340° through 0°. Truth: the wrapped error invariant — the
// ideal loop's |yaw| stays above 150° the whole run (it never heads through 0°) and it ends within
// the convergence tolerance of −170° (the Euler error the law sees is WrapPi(command − yaw)).
TEST(ClosedLoop, AYawCommandAcrossPlusMinus180TurnsTheShortWay) {
  ScenarioConfig c = LoadScenarioConfig(kPaperConfig, {"spacecraft.initial_attitude_deg=[0, 0, 170]",
                                                       "commands=[{time_s: 0, roll_deg: 0, pitch_deg: 0, yaw_deg: -170}]",
                                                       "output.log_interval_s=10"});
  double smallest_abs_yaw = kPi;
  const RunSummary s = RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t loop, const magsim_test::LoopSample& x) {
    if (loop == 0) smallest_abs_yaw = std::min(smallest_abs_yaw, std::fabs(x.attitude_rad[2]));
  }));
  EXPECT_GT(smallest_abs_yaw, 150 * kDegToRad);
  EXPECT_EQ(s.loops[0].status, "ok");
  EXPECT_LT(std::fabs(WrapPi(s.loops[0].final_attitude_rad[2] + 170 * kDegToRad)), 1.0 * kDegToRad);
}

// The whole run, epoch to epoch + duration_s, must lie in the truth's validity window
// (docs/conventions.md "Time"; IGRF-12 ends at 2020.0). Truth of "nothing left behind": the
// directory tree the run was asked to create does not exist after the error, while a directory
// that already held a user's files keeps them untouched.
TEST(ClosedLoop, RunOutsideTheModelsValidityIsRejectedAndWritesNothing) {
  const magsim_test::TempDir dir;
  const fs::path nested = dir.path() / "new" / "runs";
  auto expect_error = [&](const std::vector<std::string>& sets, const std::string& fragment) {
    try {
      RunAndWrite(Short(sets), nested.string());
      ADD_FAILURE() << "no error for " << fragment;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
      EXPECT_NE(what.find("field.allow_outside_validity: true"), std::string::npos) << what;
    }
    EXPECT_FALSE(fs::exists(dir.path() / "new")) << "an empty output directory was left behind";
  };
  expect_error({"epoch=2021-01-01T00:00:00Z"}, "epoch = 2021-01-01T00:00:00.000Z: model IGRF12");
  // The message names the key that chose the model: the truth, or the first loop flying it.
  expect_error({"epoch=2021-01-01T00:00:00Z"}, "(field.truth.model = IGRF12: name a model valid then, e.g. IGRF14");
  expect_error({"epoch=2026-12-21T00:00:00Z", "field.truth.model=IGRF14"}, "(loops[1].model.model = IGRF12:");
  // Starts 5 minutes before the end of validity; the 600 s run ends 5 minutes after it.
  expect_error({"epoch=2019-12-31T23:55:00Z"}, "epoch + duration_s = 2020-01-01T00:05:00.000Z (the run's end)");

  // A directory the user already had keeps what it held.
  const std::string kept = dir.Write("mine/notes.txt", "keep me");
  EXPECT_THROW(RunAndWrite(Short({"epoch=2021-01-01T00:00:00Z"}), (dir.path() / "mine").string()), InputError);
  EXPECT_EQ(ReadText(kept), "keep me");
  EXPECT_EQ(dir.Entries().size(), 1u);

  // Opting in runs it (and warns on stderr).
  RunAndWrite(Short({"epoch=2019-12-31T23:55:00Z", "field.allow_outside_validity=true"}), nested.string());
  EXPECT_TRUE(fs::exists(nested / "summary.json"));
}

// Truth: the directory listing. Logs an earlier run left are kept (never deleted) and reported, so a
// plot of the directory does not silently mix two runs; files that are not loop logs are ignored.
TEST(ClosedLoop, LoopLogsOfAnEarlierRunAreKeptAndReported) {
  const magsim_test::TempDir dir;
  const std::string out = (dir.path() / "run").string();
  RunAndWrite(Short({"output.log_interval_s=60"}), out);
  dir.Write("run/notes.csv", "mine\n");
  RunOutputs second;
  RunAndWrite(Short({"output.log_interval_s=60", "loops=[{name: ideal, actuation: ideal}]"}), out, &second);
  const std::vector<std::string> expected = {(fs::path(out) / "dipole.csv").string(), (fs::path(out) / "igrf.csv").string()};
  EXPECT_EQ(second.stale_logs, expected);
  EXPECT_TRUE(fs::exists(expected[0]));
  RunOutputs third;
  RunAndWrite(Short({"output.log_interval_s=60"}), out, &third);
  EXPECT_TRUE(third.stale_logs.empty());
}

// `magsim run --check` reports what the run would use. Truth: the summary.json of the same
// configuration actually run — its loop models and its whole "scenario" echo must match — and
// the refusal of an invalid run is the one RunAndWrite gives.
TEST(ClosedLoop, CheckReportsWhatTheRunUses) {
  const magsim_test::TempDir dir;
  const ScenarioConfig c = Short({"output.log_interval_s=0"});
  std::ostringstream check;
  WriteCheckJson(c, CheckScenario(c), check);
  RunAndWrite(c, dir.path().string());
  const std::string summary = ReadText((dir.path() / "summary.json").string());
  const std::string checked = check.str();
  const auto scenario_of = [](const std::string& json) { return json.substr(json.find("\"scenario\": {")); };
  EXPECT_EQ(scenario_of(checked), scenario_of(summary));
  for (const char* model : {"\"model\": \"IGRF12 dipole (n = 1)\"", "\"model\": \"IGRF12 reference (n = 13)\""}) {
    EXPECT_NE(checked.find(model), std::string::npos) << model << "\n" << checked;
    EXPECT_NE(summary.find(model), std::string::npos) << model;
  }
  EXPECT_THROW(CheckScenario(Short({"epoch=2021-01-01T00:00:00Z"})), InputError);
  EXPECT_THROW(CheckScenario(Short({"spacecraft.inertia_kgm2=[30, -40, 20]"})), InputError);
}

// Wiring (truth: the interpolated ephemeris and the shadow functions called directly at the same
// instant and place, and the ephemeris itself within the interpolation's bound, sun_track.hpp):
// with the Sun enabled, every step carries the Sun of epoch + t and the shadow model the section
// `environment.shadow` names; without it the fraction stays 1 and nothing is computed.
TEST(LoopEnvironmentSun, EnabledStepsCarryTheEphemerisAndTheConfiguredShadow) {
  for (const char* model : {"conical", "cylindrical"}) {
    const ScenarioConfig c = Short({std::string("environment.shadow=") + model});
    LoopEnvironment env(c);
    env.Update(7, true);
    EXPECT_FALSE(env.sun_enabled());
    EXPECT_EQ(env.illuminated_fraction(), 1.0);
    env.EnableSun();
    InterpolatedSun sun(c.epoch);
    for (long long k = 0; k < c.StepCount(); k += 50) {
      env.Update(k, false);
      const double t = static_cast<double>(k) * c.step_s;
      const SunPosition expected = sun.At(t);
      EXPECT_EQ(env.sun().r_Sun_I_m, expected.r_Sun_I_m);
      const Eigen::Vector3d ephemeris = LowPrecisionSunPosition(c.epoch.PlusSeconds(t)).r_Sun_I_m;
      EXPECT_LT((env.sun().r_Sun_I_m - ephemeris).norm(), 3.2e-11 * ephemeris.norm());
      EXPECT_EQ(env.illuminated_fraction(),
                IlluminatedFraction(c.environment.shadow, env.sample().r_I_m, expected.r_Sun_I_m));
    }
  }
}

// The default model (truth: the validity window printed in data/igrf/IGRF14.SHC, 2025.0–2030.0):
// a scenario that names no model for its truth and its loops flies IGRF-14, so a run dated now
// works, and its truth is the same field as naming IGRF14 explicitly.
TEST(ClosedLoop, ScenariosThatNameNoModelFlyIgrf14) {
  ScenarioConfig unnamed = Short({"epoch=2026-12-21T00:00:00Z"});
  unnamed.field.truth.model = FieldSpec{}.model;
  for (LoopConfig& loop : unnamed.loops) loop.model.model = FieldSpec{}.model;
  EXPECT_EQ(unnamed.field.truth.model, "IGRF14");
  const ScenarioConfig named = Short({"epoch=2026-12-21T00:00:00Z", "field.truth.model=IGRF14",
                                      "loops[1].model.model=IGRF14", "loops[2].model.model=IGRF14"});
  LoopEnvironment a(unnamed), b(named);
  a.Update(100, true);
  b.Update(100, true);
  EXPECT_EQ(a.B_true_I_T(), b.B_true_I_T());
}

// The look-ahead of LoopEnvironment (a block of steps computed at once, the truth and the models
// through the batch evaluator) against an independent step-by-step computation: a second
// propagator, R_OI, R_IE and the single-point field of each source at every step. Truth: the same
// formulas evaluated one step at a time must give the same bits (the batch equals the single-point
// evaluation, fieldmodels physics_test). Over three blocks and a part, with a control sample every
// second step so that the models' fields come from the block's control samples only.
TEST(LoopEnvironmentLookAhead, EqualsTheStepByStepComputationBitForBit) {
  const ScenarioConfig c = Short({"controller.control_period_s=1.0", "duration_s=400"});
  ASSERT_EQ(c.StepsPerControlSample(), 2);
  ASSERT_GT(c.StepCount(), 3 * LoopEnvironment::kLookAheadSteps);
  LoopEnvironment env(c);
  const FieldSpec degree3{"IGRF12", FieldModelKind::kDegree, 3};
  const FieldSpec simplified{"IGRF12", FieldModelKind::kSimplifiedDipole, 0};
  const Eigen::Vector3d* B3 = env.ModelField_I(degree3, "loops[1].model.model");
  const Eigen::Vector3d* Bs = env.ModelField_I(simplified, "loops[2].model.model");
  const std::unique_ptr<OrbitPropagator> orbit = MakeOrbitPropagator(c.orbit, c.epoch);
  const FieldRunContext run = FieldRunContextOf(c);
  const FieldSource truth(c.field.truth, run), model3(degree3, run), model_s(simplified, run);
  for (long long k = 0; k <= c.StepCount(); ++k) {
    const bool control = k % 2 == 0;
    env.Update(k, control);
    const double t = static_cast<double>(k) * c.step_s;
    const OrbitState s = orbit->At(t);
    OrbitSample expected;
    expected.r_I_m = s.r_I_m;
    expected.R_OI = R_OI(s.r_I_m, s.v_I_m_s);
    expected.R_IE = R_IE(GreenwichMeanSiderealAngle(c.epoch.PlusSeconds(t)));
    expected.r_E_m = expected.R_IE.transpose() * s.r_I_m;
    expected.arg_latitude_rad = s.arg_latitude_rad;
    ASSERT_EQ(env.time_s(), t);
    ASSERT_EQ(env.sample().r_I_m, expected.r_I_m) << k;
    ASSERT_EQ(env.sample().r_E_m, expected.r_E_m) << k;
    ASSERT_EQ(env.sample().R_OI, expected.R_OI) << k;
    ASSERT_EQ(env.sample().R_IE, expected.R_IE) << k;
    ASSERT_EQ(env.sample().arg_latitude_rad, expected.arg_latitude_rad) << k;
    ASSERT_EQ(env.v_I_m_s(), s.v_I_m_s) << k;
    ASSERT_EQ(env.B_true_I_T(), truth.Field_I_T(expected)) << k;
    if (control) {
      ASSERT_EQ(*B3, model3.Field_I_T(expected)) << k;
      ASSERT_EQ(*Bs, model_s.Field_I_T(expected)) << k;
      ASSERT_EQ(env.w_OI_O_rad_s(), orbit->AngularVelocity_OI_O(s)) << k;
    }
  }
  // Out of order (only tests do it): a step behind the block starts a new block there.
  env.Update(3, true);
  EXPECT_EQ(env.time_s(), 3 * c.step_s);
  EXPECT_EQ(*B3, model3.Field_I_T(env.sample()));
}

// An orbit error found ahead (SGP4 below the orbit shell) is thrown at the step it belongs to, not at
// the start of the block that found it. The runaway twin of CBERS 2 leaves the shell a day into a run
// from 2006-06-27T00:00 (tests/orbits/orbit_shell_test.cpp, hardening_test).
TEST(LoopEnvironmentLookAhead, AnOrbitErrorAheadIsThrownAtItsOwnStep) {
  const std::string entry = magsim_test::SyntheticTleEntry(0, " 91600+1");
  const std::size_t l1 = entry.find('\n') + 1, l2 = entry.find('\n', l1) + 1;
  ScenarioConfig c = LoadScenarioConfig(
      kPaperConfig, {"epoch=2006-06-27T00:00:00Z", "duration_s=90000", "step_s=10", "controller.control_period_s=10", "output.log_interval_s=0",
                     "orbit={type: tle, tle: ['" + entry.substr(l1, 69) + "', '" + entry.substr(l2, 69) + "']}"});
  // Loading checks the orbit over the run (the error would come before any step), so the run is
  // made longer after loading: the error can then only come from the propagation ahead.
  c.duration_s = 100000;
  // The first failing step, found by a propagator of its own, one step at a time.
  const std::unique_ptr<OrbitPropagator> orbit = MakeOrbitPropagator(c.orbit, c.epoch);
  long long failing = 0;
  std::string message;
  for (; failing <= c.StepCount(); ++failing) {
    try {
      orbit->At(static_cast<double>(failing) * c.step_s);
    } catch (const InputError& e) {
      message = e.what();
      break;
    }
  }
  ASSERT_FALSE(message.empty());
  ASSERT_GT(failing % LoopEnvironment::kLookAheadSteps, 0);  // inside a block, not at its start
  LoopEnvironment env(c);
  // Steps up to the one before: fine, although the block that holds them reached the failing step.
  for (long long k = 0; k < failing; ++k) env.Update(k, true);
  EXPECT_EQ(env.time_s(), static_cast<double>(failing - 1) * c.step_s);
  try {
    env.Update(failing, true);
    ADD_FAILURE() << "no error at the failing step";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

}  // namespace
}  // namespace magsim
