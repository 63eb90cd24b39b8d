// Flight modes in the closed loop. Truth sources:
//  - the resolved gain k* against a hand computation: IGRF-12 at 2016.0 by linear interpolation of
//    the file's 2015 and 2020 columns, (g10, g11, h11) = (−29431.7, −1482.9, 4770.5) nT; an equatorial
//    orbit's normal is z_I, which the GMST rotation does not move, so cos ξ_m = |g10|/|g1| →
//    ξ_m = 9.633429°, k* = 2 · 1.1067834463e-3 · (1 + sin ξ_m) · 20 = 0.0516798806 N·m·s;
//  - the exit sample replayed independently from the logged per-step rates (|w_BI_B| at every
//    control sample, the rule of control/modes/mode_sequencer.hpp counted here by a plain loop);
//  - an invariant: one pd mode (or no unloading) is today's loop, sample for sample;
//  - every bad key of the new sections gives file:line:col, the dotted key and the rule;
//  - the resolved unloading section is echoed in the scenario as configured (the typed values);
//  - wheel unloading (pitch_offset) against the closed form of its law (control/laws/unloading.hpp), with
//    the wheel momentum and the attitude error measured in the run's own log; see that test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "sim/engine/closed_loop.hpp"
#include "tests/support/loop_samples.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/outputs/run_outputs.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

using magsim_test::LoopSample;

const std::string kPaper = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";
const std::string kDetumble = std::string(MAGSIM_SOURCE_DIR) + "/configs/detumble_then_point.yaml";
const std::string kUnloading = std::string(MAGSIM_SOURCE_DIR) + "/configs/wheel_unloading.yaml";

std::string ErrorOf(const std::string& path, const std::vector<std::string>& sets) {
  try {
    LoadScenarioConfig(path, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FlightModes, BadKeysNameTheirRule) {
  EXPECT_NE(ErrorOf(kDetumble, {"modes=[{name: a, law: bdot}, {name: b, law: pd}]", "quaternion_pd=null"})
                .find("modes[0].exit = (empty): every mode but the last needs exit"),
            std::string::npos)
      << ErrorOf(kDetumble, {"modes=[{name: a, law: bdot}, {name: b, law: pd}]", "quaternion_pd=null"});
  EXPECT_NE(ErrorOf(kDetumble, {"modes=[{name: a, law: bdot, exit: {rate_below_deg_s: 1, for_s: 0.3}}, {name: b, law: pd}]", "quaternion_pd=null"})
                .find("for_s = 0.3: must be a whole multiple of the control period"),
            std::string::npos);
  // (bdot=null, quaternion_pd=null: without a mode of their law the scenario's sections would be the
// first error)
  EXPECT_NE(ErrorOf(kDetumble, {"modes=[{name: a, law: pd, max_duration_s: 10}, {name: a, law: pd}]", "bdot=null", "quaternion_pd=null"})
                .find("name = a: must be unique"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kDetumble, {"modes=[{name: a, law: pd, max_duration_s: 10}, {name: b, law: pd, max_duration_s: 5}]",
                                 "bdot=null", "quaternion_pd=null"})
                .find("the last mode never ends"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kDetumble, {"bdot.variant=classic"}).find("bdot.gain = avanzini_giulietti: avanzini_giulietti is the normalized"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kDetumble, {"bdot.gain=-1"}).find("bdot.gain = -1: must be within (0, 1e12] (A·m²·s/T for classic, N·m·s for normalized)"), std::string::npos);
  EXPECT_NE(ErrorOf(kDetumble, {"bdot.variant=bang_bang", "bdot.gain=null", "actuators.rods.max_dipole_Am2=.inf"})
                .find("bang_bang needs a finite actuators.rods.max_dipole_Am2"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kPaper, {"bdot.variant=classic"}).find("bdot: is used only with a mode with law: bdot"),
            std::string::npos)
      << ErrorOf(kPaper, {"bdot.variant=classic"});
  EXPECT_NE(ErrorOf(kDetumble, {"unloading.gain_per_s=2"}).find("unloading.gain_per_s = 2: must be within [0, 1] 1/s"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kDetumble, {"unloading.target_momentum_Nms=5"}).find("within ±actuators.wheel.max_momentum_Nms"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kDetumble, {"unloading.method=dump"}).find("unloading.method = dump: must be one of cross_product, pitch_offset"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kDetumble, {"unloading.max_offset_deg=3"}).find("unloading.max_offset_deg: is used only with unloading.method: pitch_offset"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kDetumble, {"unloading.method=pitch_offset", "unloading.max_offset_deg=40"})
                .find("unloading.max_offset_deg = 40: must be within (0, 30] °"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kDetumble, {"unloading.method=pitch_offset", "disturbances.gravity_gradient=false"})
                .find("unloading.method = pitch_offset: pitch_offset unloads through the gravity-gradient pitch torque"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kDetumble, {"unloading.method=pitch_offset", "spacecraft.inertia_kgm2=[20, 40, 20]"})
                .find("pitch_offset needs I_x and I_z to differ"),
            std::string::npos);
  // Errors in the file itself carry its line and column.
  EXPECT_NE(ErrorOf(kDetumble, {"modes=[{name: a, law: spin}]"}).find("modes[0].law = spin: must be one of bdot, pd, quaternion_pd, spin_up, momentum_bias"),
            std::string::npos)
      << ErrorOf(kDetumble, {"modes=[{name: a, law: spin}]"});
}

TEST(FlightModes, UnloadingIsEchoedAsConfigured) {
  const auto scenario_of = [](const std::vector<std::string>& sets) {
    const ScenarioConfig c = LoadScenarioConfig(kUnloading, sets);
    std::ostringstream out;
    WriteCheckJson(c, CheckScenario(c), out);
    std::string json;  // without whitespace: the writer's indentation is not the point
    for (char ch : out.str()) {
      if (ch != ' ' && ch != '\n') json += ch;
    }
    json = json.substr(json.find("\"unloading\":{"));
    return json.substr(0, json.find('}') + 1);
  };
  EXPECT_EQ(scenario_of({"unloading.max_offset_deg=3.5"}),
            "\"unloading\":{\"method\":\"pitch_offset\",\"gain_per_s\":2e-04,\"target_momentum_Nms\":0.1,"
            "\"max_offset_deg\":3.5}");
  // cross_product has no max_offset_deg (a key of pitch_offset only)
  EXPECT_EQ(scenario_of({"unloading.method=cross_product", "unloading.max_offset_deg=null"}),
            "\"unloading\":{\"method\":\"cross_product\",\"gain_per_s\":2e-04,\"target_momentum_Nms\":0.1}");
}

TEST(FlightModes, ResolvedGainMatchesHandComputation) {
  ScenarioConfig c = LoadScenarioConfig(kDetumble, {"orbit.sun_synchronous=false", "orbit.inclination_deg=0",
                                                    "orbit.j2_raan_drift=false", "duration_s=10"});
  const ScenarioCheck check = CheckScenario(c);
  EXPECT_NEAR(check.bdot_gain_resolved, 0.0516798806, 1e-9);
}

TEST(FlightModes, OnePdModeIsTodaysLoopSampleForSample) {
  const std::vector<std::string> base = {"duration_s=600", "output.log_interval_s=0.5"};
  std::vector<std::string> with = base;
  with.push_back("modes=[{name: point, law: pd}]");
  std::vector<LoopSample> a, b;
  const ScenarioConfig ca = LoadScenarioConfig(kPaper, base), cb = LoadScenarioConfig(kPaper, with);
  const RunSummary sa = RunClosedLoop(ca, magsim_test::Decoding(ca, [&](std::size_t, const LoopSample& s) { a.push_back(s); }));
  const RunSummary sb = RunClosedLoop(cb, magsim_test::Decoding(cb, [&](std::size_t, const LoopSample& s) { b.push_back(s); }));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].w_BI_B_rad_s, b[i].w_BI_B_rad_s) << i;
    ASSERT_EQ(a[i].m_B_Am2, b[i].m_B_Am2) << i;
    ASSERT_EQ(a[i].tau_wheel_Nm, b[i].tau_wheel_Nm) << i;
  }
  for (std::size_t l = 0; l < sa.loops.size(); ++l) {
    EXPECT_EQ(sa.loops[l].effort_applied_Nms, sb.loops[l].effort_applied_Nms);
    ASSERT_EQ(sb.loops[l].modes.size(), 1u);
    EXPECT_TRUE(std::isnan(sb.loops[l].detumble_time_s));  // no bdot mode
  }
}

TEST(FlightModes, DetumbleExitsAtTheReplayedSampleAndTheWheelHolds) {
  // The CubeSat-class rods make detumbling take hours; this scenario uses the paper spacecraft with
  // 30 A·m² rods, 2 h of time and a 0.5 °/s threshold held 60 s.
  ScenarioConfig c = LoadScenarioConfig(
      kDetumble, {"duration_s=7200", "output.log_interval_s=0.5",
                  "modes=[{name: detumble, law: bdot, exit: {rate_below_deg_s: 0.5, for_s: 60}}, {name: point, law: pd}]",
                  "quaternion_pd=null"});
  const double threshold = 0.5 * kDegToRad;
  const long long hold_samples = 120;  // 60 s / 0.5 s
  std::vector<std::vector<LoopSample>> logs(c.loops.size());
  const RunSummary s = RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t loop, const LoopSample& x) { logs[loop].push_back(x); }));
  for (std::size_t l = 0; l < c.loops.size(); ++l) {
    // Replay: the sample index where |w_BI_B| has been below the threshold for hold_samples samples.
    long long below_since = -1, exit = -1;
    for (long long j = 0; j < static_cast<long long>(logs[l].size()) && exit < 0; ++j) {
      if (logs[l][j].w_BI_B_rad_s.norm() < threshold) {
        if (below_since < 0) below_since = j;
        if (j - below_since >= hold_samples) exit = j;
      } else {
        below_since = -1;
      }
    }
    ASSERT_GT(exit, 0) << c.loops[l].name << " never detumbled in the replay";
    EXPECT_EQ(s.loops[l].detumble_time_s, static_cast<double>(exit) * 0.5) << c.loops[l].name;
    ASSERT_EQ(s.loops[l].modes.size(), 2u);
    EXPECT_EQ(s.loops[l].modes[1].start_s, s.loops[l].detumble_time_s);
    // The log's mode index switches at the same sample; during B-dot the wheel torque is zero.
    for (long long j = 0; j < static_cast<long long>(logs[l].size()) - 1; ++j) {
      EXPECT_EQ(logs[l][j].mode, j < exit ? 0u : 1u) << j;
      if (j < exit) {
        EXPECT_EQ(logs[l][j].tau_wheel_Nm, 0.0);
        EXPECT_EQ(logs[l][j].T_commanded_B_Nm, Eigen::Vector3d::Zero());
      }
      if (j >= exit) break;
    }
  }
}

// Unloading, configs/wheel_unloading.yaml: the paper spacecraft (I = diag(30, 40, 20) kg·m², paper
// PD gains) at 500 km with gravity gradient, holding nadir (the attitude where holding needs no torque,
// so the wheel has no drift of its own), h_w(0) = 0.15 N·m·s, target h* = 0.1 N·m·s (a momentum bias),
// igrf loop, 4 orbits at the paper's 0.5 s step. Flown three times. Truths:
//  - as shipped, pitch_offset (k_u = 2e-4 /s, Δθ_max = 5°): the closed form of the law
//    (control/laws/unloading.hpp) with L = 3n²(I_x − I_z) = 3.675e-5 N·m/rad and the PD's settled fraction
//    P/(P + L) = 0.976: saturated, it unloads at L·0.976·Δθ_max = 3.13e-6 N·m until
//    |Δh| = L Δθ_max/k_u = 0.0160 N·m·s (10 860 s), then decays at 0.976 k_u to 10 % of the initial
//    0.05 N·m·s (5 970 s more): 2.96 orbits, plus the pitch loop's lag (its slow pole 9.3e-4 rad/s
//    ≈ 0.2 orbit). Measured: 3.05. The attitude error stays below Δθ_max (the offset settles at 0.976
//    of it; measured max 4.88°).
//  - k_u = 0 (no unloading): nothing removes the error (holding nadir needs no wheel torque):
//    measured 0.05 → 0.0515 N·m·s.
//  - cross_product (k_u = 2e-4 /s): the PD cancels its torque on the wheel and keeps a pitch error
//    θ ≈ −k_u Δh/P, through which gravity gradient pushes h_w the wrong way (control/laws/unloading.hpp):
//    measured 0.05 → 0.072 N·m·s.
TEST(FlightModes, PitchOffsetUnloadingConvergesAndTheOthersDoNot) {
  const double orbit_s = 2.0 * kPi / 1.10678344633e-3;  // 500 km circular: 5 676.98 s
  const double h_target = 0.1, dh0 = 0.05;
  struct Flown {
    double last_dh;          // |h_w − h*| at the end [N·m·s]
    double converged_s;      // from then on |h_w − h*| < 10 % of the initial [s]; NaN if never
    double max_error_deg;    // largest |command − attitude| on any axis over the run (the command is nadir) [deg]
  };
  const auto fly = [&](const std::vector<std::string>& sets) {
    Flown f{0.0, std::nan(""), 0.0};
    const ScenarioConfig c = LoadScenarioConfig(kUnloading, sets);
    RunClosedLoop(c, magsim_test::Decoding(c, [&](std::size_t, const LoopSample& x) {
      const double dh = std::fabs(x.wheel_momentum_Nms - h_target);
      f.last_dh = dh;
      if (dh >= 0.1 * dh0) {
        f.converged_s = std::nan("");
      } else if (std::isnan(f.converged_s)) {
        f.converged_s = x.time_s;
      }
      for (double a : x.attitude_rad) f.max_error_deg = std::max(f.max_error_deg, std::fabs(a) / kDegToRad);
    }));
    return f;
  };
  const Flown pitch = fly({});
  ASSERT_FALSE(std::isnan(pitch.converged_s)) << "final |Δh| " << pitch.last_dh;
  EXPECT_GE(pitch.converged_s / orbit_s, 2.96);  // no faster than the saturated closed form
  EXPECT_LE(pitch.converged_s / orbit_s, 3.5);   // the closed form plus the pitch loop's lag
  EXPECT_LT(pitch.max_error_deg, 5.0);           // within Δθ_max
  const Flown none = fly({"unloading.gain_per_s=0"});
  EXPECT_GE(none.last_dh, dh0);
  const Flown cross = fly({"unloading.method=cross_product"});
  EXPECT_GT(cross.last_dh, 1.2 * dh0);
  std::printf("unloading over 4 orbits: pitch_offset below 10 %% after %.2f orbits (max error %.2f deg); "
              "|dh| at the end: none %.4f, cross_product %.4f N m s (initial %.2f)\n",
              pitch.converged_s / orbit_s, pitch.max_error_deg, none.last_dh, cross.last_dh, dh0);
}

}  // namespace
}  // namespace magsim
