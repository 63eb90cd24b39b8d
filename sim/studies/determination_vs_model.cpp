// Study `determination_vs_model`: which on-board field degree for which attitude accuracy, when the
// on-board model is also the reference vector of attitude determination. The scenario
// (configs/determination_mekf.yaml by default: the paper maneuver with a gyro-driven MEKF whose
// magnetometer reference is each loop's own model) is flown over the grid of sim/studies/model_grid.hpp
// — orbits (inclination, RAAN; each point's β angle is recorded), epochs and seeds — once per sensor
// set:
//   gyro_magnetometer       the scenario's sensors without the sun sensor (MEKF: gyro + magnetometer)
//   gyro_magnetometer_sun   the scenario's sensors as they are (MEKF: gyro + magnetometer + sun sensor)
// with one loop per on-board model. Per loop: the determination error |δθ| (RMS and maximum over the
// control samples, sunlit and eclipse RMS, NEES consistency; sim/engine/estimation_metrics.hpp), the
// true pointing error (final, and RMS after settling) and the applied effort with its penalty
// against the reference loop. Per (sensor set, model): their distributions over the grid; and per
// sensor set and accuracy X the lowest degree meeting X in at least `required_fraction` of the runs
// (for pointing: of the runs in which the reference loop meets X).
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "sim/io/general_format.hpp"
#include "sim/studies/model_grid.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {
namespace {

constexpr const char* kSensorSetNames[] = {"gyro_magnetometer", "gyro_magnetometer_sun"};

CsvCell Cell(double v) { return std::isfinite(v) ? CsvCell(v) : CsvCell(""); }

bool Finished(const GridLoopResult& l) { return l.status == "ok"; }
double RollYawPenalty(const GridLoopResult& l) { return l.penalty.available ? l.penalty.roll_yaw : std::nan(""); }
// A requirement "error ≤ X" is met by a run whose loop finished and whose figure is ≤ X.
bool DeterminationMeets(const GridLoopResult& l, double x_deg) { return Finished(l) && l.determination_rms_deg <= x_deg; }
bool PointingMeets(const GridLoopResult& l, double x_deg) {
  return Finished(l) && l.converged && l.rms_error_after_settle_deg <= x_deg;
}

// The scenario must determine its attitude with a gyro and a magnetometer (and have the sun
// sensor the second set keeps).
void CheckScenarioSensors(YamlReader& r, const std::string& path, const std::vector<std::size_t>& sets) {
  ScenarioConfig c;
  try {
    c = LoadScenarioConfig(path, {"output.log_interval_s=0"});
  } catch (const InputError& e) {
    r.Fail("scenario", e.what());
  }
  r.Require(c.sensors.attitude.DeterminesFromVectors() && c.sensors.gyro.has_value(), "scenario",
            "must determine its attitude from vectors (sensors.attitude.estimator: triad, quest or mekf) with a gyro");
  for (std::size_t s : sets) {
    r.Require(s != 1 || c.sensors.sun_sensor.has_value(), "sensor_sets",
              "gyro_magnetometer_sun needs a scenario with sensors.sun_sensor");
  }
}

}  // namespace

void RunDeterminationVsModel(StudyRun& run) {
  YamlReader& r = run.config;
  ModelGridSpec spec = ReadModelGridKeys(r, {.scenario = "configs/determination_mekf.yaml",
                                              .epochs = {"2016-01-01T00:00:00Z", "2018-04-01T00:00:00Z"},
                                              .inclinations_deg = {30, 60, 97.4},
                                              .raans_deg = {0, 60, 120, 180, 240, 300},
                                              .seeds = 2});
  const std::vector<std::string> set_names = r.StringList("sensor_sets", {kSensorSetNames[0], kSensorSetNames[1]});
  r.Require(!set_names.empty() && set_names.size() <= 2, "sensor_sets", "needs 1 or 2 of gyro_magnetometer, gyro_magnetometer_sun");
  std::vector<std::size_t> sets;
  for (const std::string& n : set_names) {
    const auto* it = std::find(std::begin(kSensorSetNames), std::end(kSensorSetNames), n);
    r.Require(it != std::end(kSensorSetNames), "sensor_sets",
              "entries must be gyro_magnetometer or gyro_magnetometer_sun (" + QuoteForMessage(n) + " is not)");
    const std::size_t s = static_cast<std::size_t>(it - std::begin(kSensorSetNames));
    r.Require(std::find(sets.begin(), sets.end(), s) == sets.end(), "sensor_sets", "entries must be unique");
    sets.push_back(s);
  }
  std::vector<double> accuracies_deg = ReadNumberList(r, "accuracy_deg", {2, 1, 0.5, 0.2, 0.1, 0.05}, 1e-6, 180.0, 50);
  r.Require(!accuracies_deg.empty(), "accuracy_deg", "needs at least one accuracy");
  const double required_fraction = ReadBounded(r, "required_fraction", 0.95, 0.0, 1.0);
  r.Require(required_fraction > 0.0, "required_fraction", "must be within (0, 1]");
  r.RejectUnknownKeys();
  CheckScenarioSensors(r, spec.scenario_path, sets);
  spec.variants = sets.size();
  const ModelGrid grid = BuildModelGrid(r, std::move(spec), [&](ScenarioConfig& c, std::size_t v) {
    if (sets[v] == 0) c.sensors.sun_sensor.reset();
  });
  const ModelGridSpec& g = grid.spec;
  const auto results = FlyModelGrid(grid, "determination_vs_model", run.threads);

  CsvTable& runs = run.output.Table(
      "determination_runs.csv",
      {"sensors", "epoch", "inclination_deg", "raan_deg", "arg_latitude_deg", "beta_deg", "seed", "model", "degree", "status", "converged",
       "determination_rms_deg", "determination_max_deg", "determination_sunlit_rms_deg", "determination_eclipse_rms_deg",
       "eclipse_sample_fraction", "nees_in_band_fraction", "max_final_error_deg", "pointing_rms_after_settle_deg",
       "settle_time_s", "effort_roll_yaw_Nms", "penalty_roll_yaw_percent"});
  for (std::size_t p = 0; p < grid.points.size(); ++p) {
    const GridPoint& x = grid.points[p];
    for (std::size_t m = 0; m < g.models.size(); ++m) {
      const GridLoopResult& l = results[p][m];
      runs.AddRow({kSensorSetNames[sets[x.variant]], g.epochs[x.epoch], g.inclinations_deg[x.inclination],
                   g.raans_deg[x.raan], g.arg_latitudes_deg[x.arg_latitude], x.beta_deg, std::to_string(x.seed), g.models[m].name, g.models[m].degree,
                   l.status, l.converged ? "true" : "false", Cell(l.determination_rms_deg),
                   Cell(l.determination_max_deg), Cell(l.determination_sunlit_rms_deg),
                   Cell(l.determination_eclipse_rms_deg), Cell(l.eclipse_sample_fraction),
                   Cell(l.nees_in_band_fraction), Cell(l.max_final_error_deg), Cell(l.rms_error_after_settle_deg),
                   Cell(l.settle_time_s), l.effort_roll_yaw_Nms, Cell(RollYawPenalty(l))});
    }
  }

  CsvTable& table = run.output.Table(
      "determination_vs_model.csv",
      {"sensors", "model", "degree", "runs", "not_converged_fraction", "determination_rms_median_deg",
       "determination_rms_p95_deg", "determination_rms_max_deg", "determination_sunlit_rms_median_deg",
       "determination_eclipse_rms_median_deg", "determination_max_p95_deg", "nees_in_band_median",
       "max_final_error_median_deg", "max_final_error_p95_deg", "pointing_rms_after_settle_median_deg",
       "pointing_rms_after_settle_p95_deg", "penalty_p25_percent", "penalty_median_percent", "penalty_p75_percent"});
  CsvTable& choice = run.output.Table("degree_for_accuracy.csv",
                                      {"sensors", "accuracy_deg", "required_fraction", "determination_degree",
                                       "determination_fraction", "pointing_runs", "pointing_degree", "pointing_fraction",
                                       "named_models_meeting_determination", "named_models_meeting_pointing"});
  JsonWriter& j = run.results;
  WriteModelGridDescription(j, grid);
  j.Number("required_fraction", required_fraction);
  j.String("determination_definition", "RMS over the control samples of the angle of the MEKF's attitude error");
  j.String("pointing_definition", "RMS of the true pointing error (max over the 3-2-1 axes) after the settle time; "
                                  "a requirement X is met by a run whose loop finished, converged and has it <= X; "
                                  "pointing fractions count only the runs in which the reference loop meets X");
  j.String("determination_requirement", "determination RMS <= X in a run whose loop finished; fraction over all runs");
  j.BeginArray("sensor_sets");
  for (std::size_t v = 0; v < sets.size(); ++v) {
    const auto in_set = [v](const GridPoint& x) { return x.variant == v; };
    const std::string set_name = kSensorSetNames[sets[v]];
    j.BeginObject();
    j.String("sensors", set_name);
    j.BeginArray("models");
    for (std::size_t m = 0; m < g.models.size(); ++m) {
      const auto describe = [&](const std::function<double(const GridLoopResult&)>& f) {
        return DescribeModel(results, grid, m, in_set, f);
      };
      const mc::Distribution det = describe([](const GridLoopResult& l) { return l.determination_rms_deg; });
      const mc::Distribution sunlit = describe([](const GridLoopResult& l) { return l.determination_sunlit_rms_deg; });
      const mc::Distribution eclipse = describe([](const GridLoopResult& l) { return l.determination_eclipse_rms_deg; });
      const mc::Distribution det_max = describe([](const GridLoopResult& l) { return l.determination_max_deg; });
      const mc::Distribution nees = describe([](const GridLoopResult& l) { return l.nees_in_band_fraction; });
      const mc::Distribution final_error = describe([](const GridLoopResult& l) { return l.max_final_error_deg; });
      const mc::Distribution pointing = describe([](const GridLoopResult& l) { return l.rms_error_after_settle_deg; });
      const mc::Distribution penalty = describe(RollYawPenalty);
      const double not_converged = ModelFraction(results, grid, m, in_set, [](const GridLoopResult& l) {
        return !(Finished(l) && l.converged);
      });
      table.AddRow({set_name, g.models[m].name, g.models[m].degree, std::to_string(det.count), not_converged,
                    Cell(det.median), Cell(det.p95), Cell(det.max), Cell(sunlit.median), Cell(eclipse.median),
                    Cell(det_max.p95), Cell(nees.median), Cell(final_error.median), Cell(final_error.p95),
                    Cell(pointing.median), Cell(pointing.p95), Cell(penalty.p25), Cell(penalty.median), Cell(penalty.p75)});
      j.BeginObject();
      j.String("name", g.models[m].name);
      j.Integer("degree", g.models[m].degree);
      j.Number("not_converged_fraction", not_converged);
      mc::WriteDistribution(j, "determination_rms_deg", det);
      mc::WriteDistribution(j, "pointing_rms_after_settle_deg", pointing);
      mc::WriteDistribution(j, "roll_yaw_penalty_percent", penalty);
      j.EndObject();
    }
    j.EndArray();
    // Which degree for which accuracy: the lowest degree_N loop meeting X in ≥ required_fraction of
    // the runs (empty: none of the degrees flown), and which named models meet it.
    j.BeginArray("degree_for_accuracy");
    for (double x : accuracies_deg) {
      int det_degree = 0, pointing_degree = 0;
      double det_fraction = std::nan(""), pointing_fraction = std::nan("");
      std::string det_named, pointing_named;
      // Pointing is judged on the runs in which the reference loop meets X: where even the truth
      // flown on board cannot point (the allocation's near-polar failures), no model can.
      const auto reference_points = [&](const GridPoint& p) { return in_set(p) && PointingMeets(results[p.index].back(), x); };
      const long long pointing_runs = std::count_if(grid.points.begin(), grid.points.end(), reference_points);
      for (std::size_t m = 0; m < g.models.size(); ++m) {
        const double fd = ModelFraction(results, grid, m, in_set, [x](const GridLoopResult& l) { return DeterminationMeets(l, x); });
        const double fp =
            ModelFraction(results, grid, m, reference_points, [x](const GridLoopResult& l) { return PointingMeets(l, x); });
        const bool is_degree = g.models[m].spec.kind == FieldModelKind::kDegree;
        const bool named = !is_degree && g.models[m].name != "reference";
        if (is_degree && det_degree == 0 && fd >= required_fraction) {
          det_degree = g.models[m].degree;
          det_fraction = fd;
        }
        if (is_degree && pointing_degree == 0 && fp >= required_fraction) {
          pointing_degree = g.models[m].degree;
          pointing_fraction = fp;
        }
        if (named && fd >= required_fraction) det_named += (det_named.empty() ? "" : " ") + g.models[m].name;
        if (named && fp >= required_fraction) pointing_named += (pointing_named.empty() ? "" : " ") + g.models[m].name;
      }
      choice.AddRow({set_name, x, required_fraction, det_degree > 0 ? CsvCell(det_degree) : CsvCell(""), Cell(det_fraction),
                     pointing_runs, pointing_degree > 0 ? CsvCell(pointing_degree) : CsvCell(""), Cell(pointing_fraction), det_named,
                     pointing_named});
      j.BeginObject();
      j.Number("accuracy_deg", x);
      j.Number("determination_degree", det_degree > 0 ? det_degree : std::nan(""));
      j.Number("pointing_degree", pointing_degree > 0 ? pointing_degree : std::nan(""));
      j.EndObject();
    }
    j.EndArray();
    j.EndObject();
  }
  j.EndArray();
}

}  // namespace magsim
