// The surface-force disturbances in the closed loop: the aerodynamic stage as the loop builds and
// calls it, the per-source log columns and the per-source statistics of summary.json, and the two
// shipped configurations. Truth sources: the flat-plate drag formula worked out by hand at the
// epoch, where the body frame is the orbital frame (initial attitude 0) built here from r and v
// (z = −r̂, y = −ĥ, x = y × z), F = −½ ρ |v_rel|² C_D A (n̂·v̂) v̂ with v_rel = v − ω⊕ ẑ × r,
// τ = r_cp × F, sign stated separately; the sum of the per-source torques is the torque the plant
// gets (T_applied of the ideal loop plus the disturbances drive the body: checked as the columns'
// definition, RMS = sqrt(mean of |T|² over the steps flown) recomputed from the lossless log).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/constants.hpp"
#include "orbits/orbit_config.hpp"
#include "orbits/orbit_propagator.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/outputs/run_outputs.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

const std::string kConfigs = std::string(MAGSIM_SOURCE_DIR) + "/configs/";

// The rows of loop 0, every step, 17 digits (the log is lossless), by column name.
struct Log {
  LogLayout layout;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& column) const { return rows.at(row).at(layout.Find(column)); }
  Eigen::Vector3d xyz(std::size_t row, const std::string& prefix) const {
    return {at(row, prefix + "_x_Nm"), at(row, prefix + "_y_Nm"), at(row, prefix + "_z_Nm")};
  }
};

RunSummary RunLogged(const ScenarioConfig& c, Log& log) {
  log.layout = LoopLogLayout(c);
  return RunClosedLoop(c, [&](std::size_t loop, LogRow row) {
    if (loop == 0) log.rows.emplace_back(row.begin(), row.end());
  });
}

TEST(DisturbancesLoop, ThePlateStageInTheLoopMatchesTheHandFormulaWithSign) {
  // One plate facing +x_B (the flight direction at attitude 0), its centre of pressure behind and
  // below the centre of mass; constant density; drag only.
  const ScenarioConfig c = LoadScenarioConfig(
      kConfigs + "cubesat_3u_disturbances.yaml",
      {"duration_s=2", "output.log_interval_s=0.5", "disturbances.gravity_gradient=false",
       "disturbances.residual_dipole_Am2=[0, 0, 0]", "disturbances.solar_radiation=false",
       "spacecraft.box=null",
       "spacecraft.surfaces=[{area_m2: 0.05, normal_B: [1, 0, 0], cp_B_m: [-0.2, 0.03, 0.1], cd: 2.5}]",
       "environment.atmosphere=constant", "environment.density_kg_m3=2e-12"});
  Log log;
  RunLogged(c, log);
  ASSERT_GE(log.rows.size(), 2u);
  // The body at t = 0 is O: its axes in I by hand.
  const OrbitState s = MakeOrbitPropagator(c.orbit, c.epoch)->At(0.0);
  const Eigen::Vector3d z = -s.r_I_m.normalized(), y = -s.r_I_m.cross(s.v_I_m_s).normalized(), x = y.cross(z);
  const Eigen::Vector3d v_rel_I = s.v_I_m_s - kEarthRotationRate_rad_s * Eigen::Vector3d(-s.r_I_m.y(), s.r_I_m.x(), 0.0);
  const Eigen::Vector3d v_B(x.dot(v_rel_I), y.dot(v_rel_I), z.dot(v_rel_I));
  const double V = v_B.norm();
  const Eigen::Vector3d v_hat = v_B / V;
  ASSERT_GT(v_hat.x(), 0.99);  // the plate faces the flow
  const Eigen::Vector3d F = -0.5 * 2e-12 * V * V * 2.5 * 0.05 * v_hat.x() * v_hat;
  const Eigen::Vector3d expected = Eigen::Vector3d(-0.2, 0.03, 0.1).cross(F);
  const Eigen::Vector3d logged = log.xyz(0, "T_aero");
  EXPECT_LT((logged - expected).norm(), 1e-6 * expected.norm()) << logged.transpose() << " vs " << expected.transpose();
  // Sign: F ≈ −|F| x̂_B at the centre of pressure 0.1 m above (+z) → τ_y = c_z F_x < 0; 0.03 m to +y → τ_z = −c_y F_x > 0.
  EXPECT_LT(logged.y(), 0.0);
  EXPECT_GT(logged.z(), 0.0);
  // The sources that are off log zeros.
  EXPECT_EQ(log.xyz(0, "T_gg"), Eigen::Vector3d::Zero());
  EXPECT_EQ(log.xyz(0, "T_srp"), Eigen::Vector3d::Zero());
}

TEST(DisturbancesLoop, SummaryStatisticsAreTheRmsAndMaxOfTheLoggedTorques) {
  const ScenarioConfig c = LoadScenarioConfig(kConfigs + "cubesat_3u_disturbances.yaml",
                                              {"duration_s=300", "output.log_interval_s=0.5", "output.log_digits=17"});
  Log log;
  const RunSummary summary = RunLogged(c, log);
  const std::vector<DisturbanceTorqueStats>& stats = summary.loops.at(0).disturbance_torques;
  ASSERT_EQ(stats.size(), kDisturbances.size());
  const std::size_t flown = log.rows.size() - 1;  // the final instant's row is not a step
  for (std::size_t i = 0; i < kDisturbances.size(); ++i) {
    const std::string prefix = "T_" + std::string(kDisturbances[i].column);
    double sum2 = 0.0, max = 0.0;
    for (std::size_t r = 0; r < flown; ++r) {
      sum2 += log.xyz(r, prefix).squaredNorm();
      max = std::max(max, log.xyz(r, prefix).norm());
    }
    EXPECT_EQ(stats[i].source, kDisturbances[i].name);
    EXPECT_TRUE(stats[i].on) << prefix;  // the shipped file turns every source on
    EXPECT_GT(stats[i].rms_Nm, 0.0) << prefix;
    EXPECT_NEAR(stats[i].rms_Nm, std::sqrt(sum2 / static_cast<double>(flown)), 1e-12 * stats[i].rms_Nm) << prefix;
    EXPECT_NEAR(stats[i].max_Nm, max, 1e-12 * max) << prefix;
    EXPECT_EQ(log.xyz(flown, prefix), Eigen::Vector3d::Zero()) << prefix;  // nothing applied after the end
  }
  std::ostringstream json;
  WriteSummaryJson(c, summary, json);
  EXPECT_NE(json.str().find("\"disturbance_torques\""), std::string::npos);
  EXPECT_NE(json.str().find("\"source\": \"aerodynamic\""), std::string::npos) << json.str().substr(0, 3000);
}

// The comma-separated cells of one CSV line (the summary's cells hold no commas: names and numbers).
std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// Every `"key": value` of a JSON text in document order, the value's text up to the next ',' or
// '}' (the numbers and booleans of the disturbance_torques objects).
std::vector<std::string> JsonValuesOf(const std::string& json, const std::string& key) {
  std::vector<std::string> values;
  const std::string quoted = "\"" + key + "\": ";
  for (std::size_t at = json.find(quoted); at != std::string::npos; at = json.find(quoted, at + 1)) {
    const std::size_t begin = at + quoted.size();
    values.push_back(json.substr(begin, json.find_first_of(",}\n", begin) - begin));
  }
  return values;
}

// summary.csv carries summary.json's per-source statistics. Truth: the JSON text the same summary
// writes (an independent writer of the same numbers: both print the shortest round-trip text, so
// the cells must equal the JSON values character for character); a source that is off is blank.
TEST(DisturbancesLoop, SummaryCsvHasTheJsonStatisticsOfEverySource) {
  const ScenarioConfig c = LoadScenarioConfig(kConfigs + "cubesat_3u_disturbances.yaml",
                                              {"duration_s=60", "output.log_interval_s=0",
                                               "disturbances.residual_dipole_Am2=[0, 0, 0]"});  // one source off
  const RunSummary summary = RunClosedLoop(c);
  std::ostringstream json, csv;
  WriteSummaryJson(c, summary, json);
  WriteSummaryCsv(summary, csv);
  const std::vector<std::string> on = JsonValuesOf(json.str(), "on");
  const std::vector<std::string> rms = JsonValuesOf(json.str(), "rms_Nm");
  const std::vector<std::string> max = JsonValuesOf(json.str(), "max_Nm");
  ASSERT_EQ(rms.size(), summary.loops.size() * kDisturbances.size());
  ASSERT_EQ(on.size(), rms.size());
  ASSERT_EQ(max.size(), rms.size());

  std::istringstream lines(csv.str());
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  const std::vector<std::string> header = SplitCsv(line);
  std::size_t loop = 0;
  int compared = 0, blank = 0;
  while (std::getline(lines, line)) {
    const std::vector<std::string> row = SplitCsv(line);
    ASSERT_EQ(row.size(), header.size()) << line;
    for (std::size_t i = 0; i < kDisturbances.size(); ++i) {
      const std::string stem = "T_" + std::string(kDisturbances[i].column);
      const auto column = [&](const std::string& name) {
        const auto it = std::find(header.begin(), header.end(), name);
        EXPECT_NE(it, header.end()) << name;
        return static_cast<std::size_t>(it - header.begin());
      };
      const std::size_t j = loop * kDisturbances.size() + i;
      if (on[j] == "true") {
        EXPECT_EQ(row[column(stem + "_rms_Nm")], rms[j]) << stem;
        EXPECT_EQ(row[column(stem + "_max_Nm")], max[j]) << stem;
        EXPECT_GT(std::stod(row[column(stem + "_rms_Nm")]), 0.0) << stem;
        ++compared;
      } else {
        EXPECT_EQ(row[column(stem + "_rms_Nm")], "") << stem;
        EXPECT_EQ(row[column(stem + "_max_Nm")], "") << stem;
        ++blank;
      }
    }
    ++loop;
  }
  EXPECT_EQ(loop, summary.loops.size());
  EXPECT_EQ(compared, 3 * static_cast<int>(loop));  // gravity gradient, drag, SRP
  EXPECT_EQ(blank, static_cast<int>(loop));         // the residual dipole
}

TEST(DisturbancesLoop, WithoutASurfaceForceTheLogsAndSummaryKeepTheirLayout) {
  for (const char* name : {"paper_maneuver.yaml", "wheel_unloading.yaml"}) {
    const ScenarioConfig c = LoadScenarioConfig(kConfigs + name, {"duration_s=20"});
    EXPECT_EQ(LoopLogLayout(c).Find("T_gg_x_Nm"), static_cast<std::size_t>(-1)) << name;
    const RunSummary s = RunClosedLoop(c);
    for (const LoopMetrics& L : s.loops) EXPECT_TRUE(L.disturbance_torques.empty()) << name;
    std::ostringstream json;
    WriteSummaryJson(c, s, json);
    EXPECT_EQ(json.str().find("disturbance_torques"), std::string::npos) << name;
    std::ostringstream csv;
    WriteSummaryCsv(s, csv);
    EXPECT_EQ(csv.str().find("_rms_Nm"), std::string::npos) << name;
  }
}

TEST(DisturbancesLoop, TheShippedConfigurationsRunAndStayPointed) {
  for (const char* name : {"cubesat_3u_disturbances.yaml", "microsat_disturbances.yaml"}) {
    const RunSummary s = RunClosedLoop(LoadScenarioConfig(kConfigs + name, {"duration_s=600"}));
    for (const LoopMetrics& L : s.loops) {
      EXPECT_EQ(L.status, "ok") << name << " " << L.name;
      // Nadir held against the disturbances: within 1° at the end.
      for (double e : L.final_error_rad) EXPECT_LT(std::fabs(e), 1.0 * kDegToRad) << name << " " << L.name;
      ASSERT_EQ(L.disturbance_torques.size(), kDisturbances.size());
      for (const DisturbanceTorqueStats& d : L.disturbance_torques) EXPECT_GT(d.rms_Nm, 0.0) << name << " " << d.source;
    }
  }
}

}  // namespace
}  // namespace magsim
