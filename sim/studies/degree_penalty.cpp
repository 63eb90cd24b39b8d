// Study `degree_penalty`: the paper's question asked of the whole closed loop — what does a lower
// on-board field degree cost? The scenario (configs/paper_maneuver.yaml by default) is flown over a
// grid of orbits (inclination, RAAN), epochs and seeds (sim/studies/model_grid.hpp), each run with
// one allocation loop per on-board model (the named dipoles, degree 1 … 13, and the truth flown on
// board as `reference`). Per run and loop: the roll+yaw effort penalty against the reference,
// convergence and the settle time; per model (over the whole grid and per inclination) the penalty
// distribution (p5, p25, median, p75, p95), the not-converged fraction and the settle-time
// distribution. Penalties exist only for runs in which both the loop and the reference finished
// (status ok); a loop that stopped counts as not converged.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "sim/io/general_format.hpp"
#include "sim/studies/model_grid.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {
namespace {

CsvCell Cell(double v) { return std::isfinite(v) ? CsvCell(v) : CsvCell(""); }

bool NotConverged(const GridLoopResult& l) { return !(l.status == "ok" && l.converged); }
double RollYawPenalty(const GridLoopResult& l) { return l.penalty.available ? l.penalty.roll_yaw : std::nan(""); }
double SettleTime(const GridLoopResult& l) { return l.converged ? l.settle_time_s : std::nan(""); }
double SettlingTime(const GridLoopResult& l) { return l.settling_time_s; }

// The interquartile ranges a user measured at 45° with a Monte Carlo grid of renamed loops (the task
// that asked for this study quotes them); summary.json puts ours beside them.
struct CrudeIqr {
  int degree;
  double p25_percent, p75_percent;
};
constexpr CrudeIqr kCrudeIqrAt45[] = {{1, -22.0, 20.0}, {3, -3.0, 1.4}, {8, -0.1, 0.1}};

}  // namespace

void RunDegreePenalty(StudyRun& run) {
  YamlReader& r = run.config;
  ModelGridSpec spec = ReadModelGridKeys(r, {.scenario = "configs/paper_maneuver.yaml",
                                              .epochs = {"2016-01-01T00:00:00Z", "2018-07-01T00:00:00Z"},
                                              .inclinations_deg = {0, 30, 45, 60, 75, 90, 97.4},
                                              .raans_deg = {0, 90, 180, 270},
                                              .arg_latitudes_deg = {0, 90, 180, 270}});
  r.RejectUnknownKeys();
  const ModelGrid grid = BuildModelGrid(r, std::move(spec));
  const ModelGridSpec& g = grid.spec;
  const auto results = FlyModelGrid(grid, "degree_penalty", run.threads);

  CsvTable& runs = run.output.Table(
      "degree_penalty_runs.csv",
      {"epoch", "inclination_deg", "raan_deg", "arg_latitude_deg", "beta_deg", "seed", "model", "degree", "status",
       "converged", "settle_time_s", "settling_time_s", "max_final_error_deg", "effort_roll_yaw_Nms", "dipole_effort_Am2s", "penalty_roll_yaw_percent",
       "penalty_dipole_effort_percent"});
  for (std::size_t p = 0; p < grid.points.size(); ++p) {
    const GridPoint& x = grid.points[p];
    for (std::size_t m = 0; m < g.models.size(); ++m) {
      const GridLoopResult& l = results[p][m];
      runs.AddRow({g.epochs[x.epoch], g.inclinations_deg[x.inclination], g.raans_deg[x.raan],
                   g.arg_latitudes_deg[x.arg_latitude], x.beta_deg, std::to_string(x.seed), g.models[m].name,
                   g.models[m].degree, l.status, l.converged ? "true" : "false", Cell(l.settle_time_s),
                   Cell(l.settling_time_s), Cell(l.max_final_error_deg), l.effort_roll_yaw_Nms, l.dipole_effort_Am2s,
                   Cell(RollYawPenalty(l)), Cell(l.penalty.available ? l.penalty.dipole_effort : std::nan(""))});
    }
  }

  // Per group (the whole grid, then each inclination) and model.
  CsvTable& table = run.output.Table(
      "degree_penalty.csv",
      {"inclination_deg", "model", "degree", "runs", "with_penalty", "not_converged_fraction", "penalty_p5_percent",
       "penalty_p25_percent", "penalty_median_percent", "penalty_p75_percent", "penalty_p95_percent",
       "abs_penalty_median_percent", "abs_penalty_p95_percent", "settle_time_median_s", "settle_time_p95_s",
       "settle_time_max_s", "settling_time_median_s", "settling_time_p95_s"});
  std::vector<std::pair<std::string, std::function<bool(const GridPoint&)>>> groups = {
      {"all", [](const GridPoint&) { return true; }}};
  for (std::size_t i = 0; i < g.inclinations_deg.size(); ++i) {
    groups.push_back({FormatDouble(g.inclinations_deg[i]), [i](const GridPoint& x) { return x.inclination == i; }});
  }
  for (const auto& [name, select] : groups) {
    for (std::size_t m = 0; m < g.models.size(); ++m) {
      const mc::Distribution pen = DescribeModel(results, grid, m, select, RollYawPenalty);
      const mc::Distribution abs_pen =
          DescribeModel(results, grid, m, select, [](const GridLoopResult& l) { return std::fabs(RollYawPenalty(l)); });
      const mc::Distribution settle = DescribeModel(results, grid, m, select, SettleTime);
      const mc::Distribution settling = DescribeModel(results, grid, m, select, SettlingTime);
      const double not_converged = ModelFraction(results, grid, m, select, NotConverged);
      const long long n = static_cast<long long>(std::count_if(grid.points.begin(), grid.points.end(), select));
      table.AddRow({name, g.models[m].name, g.models[m].degree, std::to_string(n), std::to_string(pen.count),
                    not_converged, Cell(pen.p5), Cell(pen.p25), Cell(pen.median), Cell(pen.p75), Cell(pen.p95),
                    Cell(abs_pen.median), Cell(abs_pen.p95), Cell(settle.median), Cell(settle.p95), Cell(settle.max),
                    Cell(settling.median), Cell(settling.p95)});
    }
  }

  JsonWriter& j = run.results;
  WriteModelGridDescription(j, grid);
  j.String("penalty_definition", "100 (E_model - E_reference) / E_reference of the applied roll+yaw effort, per run; "
                                 "only runs whose model and reference loops both finished");
  j.String("not_converged_definition", "the loop stopped (rate_bound, non_finite) or did not stay within "
                                       "metrics.convergence_tolerance_deg to the end");
  j.BeginArray("models");
  const auto all = [](const GridPoint&) { return true; };
  for (std::size_t m = 0; m < g.models.size(); ++m) {
    j.BeginObject();
    j.String("name", g.models[m].name);
    j.Integer("degree", g.models[m].degree);
    j.Number("not_converged_fraction", ModelFraction(results, grid, m, all, NotConverged));
    mc::WriteDistribution(j, "roll_yaw_penalty_percent", DescribeModel(results, grid, m, all, RollYawPenalty));
    mc::WriteDistribution(j, "settle_time_s", DescribeModel(results, grid, m, all, SettleTime));
    mc::WriteDistribution(j, "settling_time_s", DescribeModel(results, grid, m, all, SettlingTime));
    j.EndObject();
  }
  j.EndArray();
  // Ours beside the crude Monte Carlo grid's interquartile ranges at 45°, when 45° is in the grid.
  const auto at45 = std::find(g.inclinations_deg.begin(), g.inclinations_deg.end(), 45.0);
  j.BeginArray("iqr_at_45deg_vs_crude_grid");
  if (at45 != g.inclinations_deg.end()) {
    const std::size_t i45 = static_cast<std::size_t>(at45 - g.inclinations_deg.begin());
    for (const CrudeIqr& c : kCrudeIqrAt45) {
      for (std::size_t m = 0; m < g.models.size(); ++m) {
        if (g.models[m].name != "degree_" + std::to_string(c.degree)) continue;
        const mc::Distribution d =
            DescribeModel(results, grid, m, [i45](const GridPoint& x) { return x.inclination == i45; }, RollYawPenalty);
        j.BeginObject();
        j.Integer("degree", c.degree);
        j.Numbers("crude_iqr_percent", {c.p25_percent, c.p75_percent});
        j.Numbers("iqr_percent", {d.p25, d.p75});
        j.Integer("runs", d.count);
        j.EndObject();
      }
    }
  }
  j.EndArray();
}

}  // namespace magsim
