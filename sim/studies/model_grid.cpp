#include "sim/studies/model_grid.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "environment/sun.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/io/general_format.hpp"
#include "sim/studies/parallel_runs.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {
namespace {

constexpr std::size_t kMaxGridRuns = 100000;

// The named truncations a study may fly besides `degree: N`, with the degree each one evaluates.
struct NamedModel {
  const char* name;
  FieldModelKind kind;
  int degree;
};
constexpr NamedModel kNamedModels[] = {
    {"simplified_dipole", FieldModelKind::kSimplifiedDipole, 0}, {"centered_dipole", FieldModelKind::kCenteredDipole, 1},
    {"dipole", FieldModelKind::kDipole, 1},           {"quadrupole", FieldModelKind::kQuadrupole, 2},
    {"octupole", FieldModelKind::kOctupole, 3},       {"sedecimupole", FieldModelKind::kSedecimupole, 4},
};

// Sun elevation above the orbit plane: β = asin(n̂·ŝ), n̂ = (sin i sin Ω, −sin i cos Ω, cos i) the
// orbit normal in I (Vallado 4th ed. §5.3, "beta angle").
double BetaAngle_deg(double inclination_deg, double raan_deg, UtcTime epoch) {
  const double i = inclination_deg * kDegToRad, raan = raan_deg * kDegToRad;
  const Eigen::Vector3d n_I(std::sin(i) * std::sin(raan), -std::sin(i) * std::cos(raan), std::cos(i));
  const Eigen::Vector3d s_I = LowPrecisionSunPosition(epoch).r_Sun_I_m.normalized();
  return std::asin(std::clamp(n_I.dot(s_I), -1.0, 1.0)) * kRadToDeg;
}

double Deg(double rad) { return rad * kRadToDeg; }

// The scenario with the grid point's `--set`s, changed by `adapt` and checked (model files and
// validity over the run) before any run starts; an error names the point at the study's `epochs`.
ScenarioConfig LoadPoint(YamlReader& r, const std::string& path, std::vector<std::string> sets,
                         const std::vector<std::string>& orbit_sets, const std::function<void(ScenarioConfig&)>& adapt) {
  sets.insert(sets.end(), orbit_sets.begin(), orbit_sets.end());
  try {
    ScenarioConfig c = LoadScenarioConfig(path, sets);
    adapt(c);
    CheckScenario(c);
    return c;
  } catch (const InputError& e) {
    std::string where = "the scenario with";
    for (const std::string& s : orbit_sets) where += " " + s;
    r.Fail("epochs", where + ": " + e.what());
  }
}

GridLoopResult LoopResult(const RunSummary& s, const LoopMetrics& m) {
  GridLoopResult o;
  o.status = m.status;
  o.converged = m.converged;
  o.settle_time_s = m.settle_time_s;
  o.settling_time_s = m.settling_time_s;
  o.max_final_error_deg = 0.0;
  for (double e : m.final_error_rad) o.max_final_error_deg = std::max(o.max_final_error_deg, std::fabs(Deg(e)));
  if (m.status != "ok") o.max_final_error_deg = std::nan("");  // a stopped loop measured no final state
  o.rms_error_after_settle_deg = Deg(m.rms_error_after_settle_rad);
  o.effort_roll_yaw_Nms = m.effort_applied_Nms.x() + m.effort_applied_Nms.z();
  o.dipole_effort_Am2s = m.dipole_effort_Am2s;
  o.penalty = ComputePenalty(s, m.name, "reference");
  const double nan = std::nan("");
  o.determination_rms_deg = o.determination_max_deg = o.determination_sunlit_rms_deg = nan;
  o.determination_eclipse_rms_deg = o.eclipse_sample_fraction = o.nees_in_band_fraction = nan;
  if (m.estimation) {
    const EstimationMetrics& e = *m.estimation;
    o.determination_rms_deg = Deg(e.whole.Rms_rad());
    o.determination_max_deg = Deg(e.whole.Max_rad());
    o.determination_sunlit_rms_deg = Deg(e.sunlit.Rms_rad());
    o.determination_eclipse_rms_deg = Deg(e.eclipse.Rms_rad());
    if (e.whole.samples > 0) {
      o.eclipse_sample_fraction = static_cast<double>(e.eclipse.samples) / static_cast<double>(e.whole.samples);
    }
    o.nees_in_band_fraction = e.NeesInBandFraction();
  }
  return o;
}

}  // namespace

ModelGridSpec ReadModelGridKeys(YamlReader& r, const ModelGridDefaults& d) {
  ModelGridSpec g;
  g.scenario_path = r.String("scenario", d.scenario);
  g.model = r.String("model", "");
  r.Require(std::all_of(g.model.begin(), g.model.end(),
                        [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/'; }),
            "model", "must be a model name or path of letters, digits, _, -, . and /");
  g.duration_s = ReadBounded(r, "duration_s", 0.0, 0.0, 1e7);
  g.epochs = r.StringList("epochs", d.epochs);
  r.Require(!g.epochs.empty() && g.epochs.size() <= 50, "epochs", "needs 1 to 50 UTC ISO-8601 epochs");
  for (const std::string& e : g.epochs) {
    try {
      (void)ParseUtcIso8601(e, "epochs");
    } catch (const InputError&) {
      r.Fail("epochs", "every entry must be a UTC ISO-8601 time such as 2016-01-01T00:00:00Z (" + QuoteForMessage(e) + " is not)");
    }
  }
  g.inclinations_deg = ReadNumberList(r, "inclination_deg", d.inclinations_deg, 0.0, 180.0, 50);
  r.Require(!g.inclinations_deg.empty(), "inclination_deg", "needs at least one inclination");
  g.raans_deg = ReadNumberList(r, "raan_deg", d.raans_deg, -360.0, 360.0, 100);
  r.Require(!g.raans_deg.empty(), "raan_deg", "needs at least one RAAN");
  g.arg_latitudes_deg = ReadNumberList(r, "arg_latitude_deg", d.arg_latitudes_deg, -360.0, 360.0, 100);
  r.Require(!g.arg_latitudes_deg.empty(), "arg_latitude_deg", "needs at least one argument of latitude");
  g.seeds = ReadBoundedInteger(r, "seeds", d.seeds, 1, 1000);
  g.first_seed = ReadBoundedInteger(r, "first_seed", 1, 0, 2000000000);
  const std::vector<double> degrees = ReadRange(r, "degrees", 1, 13, 1, 1, 16);
  for (double v : degrees) r.Require(v == std::floor(v), "degrees", "values must be integers");
  const std::vector<std::string> named = r.StringList("named_models", {"simplified_dipole", "centered_dipole"});
  for (std::size_t i = 0; i < named.size(); ++i) {
    const auto* it = std::find_if(std::begin(kNamedModels), std::end(kNamedModels),
                                  [&](const NamedModel& m) { return named[i] == m.name; });
    r.Require(it != std::end(kNamedModels), "named_models",
              "entries must be simplified_dipole, centered_dipole, dipole, quadrupole, octupole or sedecimupole (" +
                  QuoteForMessage(named[i]) + " is not)");
    r.Require(std::find(named.begin(), named.begin() + static_cast<long>(i), named[i]) == named.begin() + static_cast<long>(i),
              "named_models", "entries must be unique");
    FieldSpec spec;
    spec.kind = it->kind;
    g.models.push_back({it->name, spec, it->degree});
  }
  for (double v : degrees) {
    FieldSpec spec;
    spec.kind = FieldModelKind::kDegree;
    spec.degree = static_cast<int>(v);
    g.models.push_back({"degree_" + std::to_string(spec.degree), spec, spec.degree});
  }
  g.models.push_back({"reference", FieldSpec{}, 0});  // resolved against the truth in BuildModelGrid
  return g;
}

std::size_t ModelGrid::ConfigIndex(const GridPoint& p) const {
  const std::size_t orbit = (p.epoch * spec.inclinations_deg.size() + p.inclination) * spec.raans_deg.size() + p.raan;
  return (p.variant * spec.epochs.size() * spec.inclinations_deg.size() * spec.raans_deg.size() + orbit) *
             spec.arg_latitudes_deg.size() +
         p.arg_latitude;
}

ModelGrid BuildModelGrid(YamlReader& r, ModelGridSpec spec,
                         const std::function<void(ScenarioConfig&, std::size_t)>& variant) {
  ModelGrid grid;
  const std::size_t total = spec.variants * spec.epochs.size() * spec.inclinations_deg.size() * spec.raans_deg.size() *
                            spec.arg_latitudes_deg.size() * static_cast<std::size_t>(spec.seeds);
  r.Require(total <= kMaxGridRuns, "seeds",
            "variants × epochs × inclinations × RAANs × arguments of latitude × seeds exceeds " +
                std::to_string(kMaxGridRuns) + " runs");
  std::vector<std::string> sets = {"output.log_interval_s=0"};
  if (spec.duration_s > 0.0) sets.push_back("duration_s=" + FormatDouble(spec.duration_s));
  if (!spec.model.empty()) {
    // The truth at its full degree; the scenario's own loops name their own models and are replaced below.
    ScenarioConfig probe;
    try {
      probe = LoadScenarioConfig(spec.scenario_path, sets);
    } catch (const InputError& e) {
      r.Fail("scenario", e.what());
    }
    try {
      (void)LoadModel(spec.model, probe.field.data_dir);
    } catch (const InputError& e) {
      r.Fail("model", e.what());
    }
    // The scenario's loops name their own files (valid perhaps not at the grid's epochs): one
    // placeholder loop on the new truth stands in until BuildModelGrid replaces them.
    const std::string truth = "{model: " + spec.model + ", kind: reference}";
    sets.insert(sets.end(), {"field.truth=" + truth, "loops=[{name: reference, actuation: allocation, model: " + truth + "}]"});
  }
  ScenarioConfig base;
  try {
    base = LoadScenarioConfig(spec.scenario_path, sets);
  } catch (const InputError& e) {
    r.Fail("scenario", e.what());
  }
  // The on-board models are truncations of the truth's own file, so degree = the file's maximum is the truth.
  const FieldSpec truth = base.field.truth;
  r.Require(truth.kind != FieldModelKind::kSimplifiedDipole, "scenario", "its truth field must be a spherical-harmonic model");
  int max_degree = 0;
  try {
    max_degree = LoadModel(truth.model, base.field.data_dir)->max_degree();
  } catch (const InputError& e) {
    r.Fail("scenario", e.what());
  }
  for (GridModel& m : spec.models) {
    if (m.name == "reference") {
      m.spec = truth;
      m.degree = TruncationDegree(HarmonicKind(truth.kind), truth.degree, max_degree);
      continue;
    }
    m.spec.model = truth.model;
    r.Require(m.degree <= max_degree, m.spec.kind == FieldModelKind::kDegree ? "degrees" : "named_models",
              "must not exceed the truth file's maximum degree " + std::to_string(max_degree) + " (" + truth.model + ")");
  }
  std::vector<LoopConfig> loops;
  for (const GridModel& m : spec.models) loops.push_back({m.name, Actuation::kAllocation, LoopField::kModel, m.spec});

  grid.configs.reserve(total / static_cast<std::size_t>(spec.seeds));
  for (std::size_t v = 0; v < spec.variants; ++v) {
    for (const std::string& epoch : spec.epochs) {
      for (double inclination : spec.inclinations_deg) {
        for (double raan : spec.raans_deg) {
          for (double u : spec.arg_latitudes_deg) {
            const std::vector<std::string> orbit_sets = {
                "epoch=" + epoch, "orbit.sun_synchronous=false", "orbit.inclination_deg=" + FormatDouble(inclination),
                "orbit.raan_deg=" + FormatDouble(raan), "orbit.arg_latitude_deg=" + FormatDouble(u)};
            ScenarioConfig c = LoadPoint(r, spec.scenario_path, sets, orbit_sets, [&](ScenarioConfig& x) {
              if (variant) variant(x, v);
              x.loops = loops;
              x.penalty_reference = "reference";
            });
            grid.configs.push_back(std::move(c));
          }
        }
      }
    }
  }
  grid.points.reserve(total);
  for (std::size_t v = 0; v < spec.variants; ++v) {
    for (std::size_t e = 0; e < spec.epochs.size(); ++e) {
      const UtcTime epoch = ParseUtcIso8601(spec.epochs[e], "epochs");
      for (std::size_t i = 0; i < spec.inclinations_deg.size(); ++i) {
        for (std::size_t a = 0; a < spec.raans_deg.size(); ++a) {
          const double beta_deg = BetaAngle_deg(spec.inclinations_deg[i], spec.raans_deg[a], epoch);
          for (std::size_t u = 0; u < spec.arg_latitudes_deg.size(); ++u) {
            for (int s = 0; s < spec.seeds; ++s) {
              grid.points.push_back({grid.points.size(), v, e, i, a, u,
                                     static_cast<std::uint64_t>(spec.first_seed) + static_cast<std::uint64_t>(s), beta_deg});
            }
          }
        }
      }
    }
  }
  grid.spec = std::move(spec);
  return grid;
}

void WriteModelGridDescription(JsonWriter& j, const ModelGrid& grid) {
  const ModelGridSpec& g = grid.spec;
  j.String("scenario", g.scenario_path);
  j.String("truth_model", grid.configs.front().field.truth.model);
  j.Number("duration_s", grid.configs.front().duration_s);
  j.Number("step_s", grid.configs.front().step_s);
  j.Integer("runs", static_cast<long long>(grid.points.size()));
  j.Integer("loops_per_run", static_cast<long long>(g.models.size()));
  j.BeginArray("epochs");
  for (const std::string& e : g.epochs) j.String("", e);
  j.EndArray();
  j.Numbers("inclination_deg", g.inclinations_deg);
  j.Numbers("raan_deg", g.raans_deg);
  j.Numbers("arg_latitude_deg", g.arg_latitudes_deg);
  j.Integer("seeds", g.seeds);
}

std::vector<GridLoopResult> FlyGridPoint(const ModelGrid& grid, const GridPoint& point) {
  ScenarioConfig c = grid.configs[grid.ConfigIndex(point)];
  c.seed = point.seed;
  const RunSummary s = RunClosedLoop(c);
  std::vector<GridLoopResult> out;
  out.reserve(s.loops.size());
  for (const LoopMetrics& m : s.loops) out.push_back(LoopResult(s, m));
  return out;
}

std::vector<std::vector<GridLoopResult>> FlyModelGrid(const ModelGrid& grid, const std::string& label, int threads) {
  std::vector<std::vector<GridLoopResult>> results(grid.points.size());
  RunIndexedInParallel(grid.points.size(), threads, label, "runs",
                       [&](std::size_t i) { results[i] = FlyGridPoint(grid, grid.points[i]); });
  return results;
}

mc::Distribution DescribeModel(const std::vector<std::vector<GridLoopResult>>& results, const ModelGrid& grid,
                               std::size_t m, const std::function<bool(const GridPoint&)>& select,
                               const std::function<double(const GridLoopResult&)>& figure) {
  std::vector<double> values;
  for (std::size_t p = 0; p < grid.points.size(); ++p) {
    if (!select(grid.points[p])) continue;
    const double v = figure(results[p][m]);
    if (std::isfinite(v)) values.push_back(v);
  }
  return mc::Describe(values);
}

double ModelFraction(const std::vector<std::vector<GridLoopResult>>& results, const ModelGrid& grid, std::size_t m,
                     const std::function<bool(const GridPoint&)>& select,
                     const std::function<bool(const GridLoopResult&)>& passes) {
  long long n = 0, k = 0;
  for (std::size_t p = 0; p < grid.points.size(); ++p) {
    if (!select(grid.points[p])) continue;
    ++n;
    k += passes(results[p][m]);
  }
  return n > 0 ? static_cast<double>(k) / static_cast<double>(n) : std::nan("");
}

}  // namespace magsim
