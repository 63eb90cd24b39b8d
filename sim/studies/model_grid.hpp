#pragma once
/// The engine path of the closed-loop studies that compare on-board field models (degree_penalty,
/// determination_vs_model): one `magsim run` scenario flown at every point of a grid
///   sensor variant × epoch × inclination × RAAN × argument of latitude at the start × seed
/// with ONE loop per on-board model in the same run, so every model sees the same truth (orbit,
/// true field, the same sensor noise streams: they are seeded from the run seed only), and the
/// per-loop metrics are reduced to per-model statistics afterwards. The last model is always the
/// `reference`: the scenario's truth field flown on board, against which every penalty is taken
/// (100 (E_loop − E_reference)/E_reference of the applied roll+yaw effort, sim/outputs/run_outputs.hpp).
///
/// Grid keys (docs/studies.md): `scenario`, `model` (replaces the scenario's truth), `duration_s`,
/// `epochs` (UTC ISO-8601 texts),
/// `inclination_deg`, `raan_deg`, `arg_latitude_deg` (lists), `seeds`, `first_seed`, `degrees: {from, to, step}`,
/// `named_models` (simplified_dipole, centered_dipole). Orbits are the scenario's circular orbit at
/// each inclination (not sun-synchronous), RAAN and starting argument of latitude; the on-board models are truncations of the
/// truth's coefficient file. Runs are spread over threads and stored by index: the results do not
/// depend on the thread count.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "environment/field_spec.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/io/json_writer.hpp"
#include "sim/io/yaml_reader.hpp"
#include "sim/montecarlo/statistics.hpp"
#include "sim/outputs/run_outputs.hpp"

namespace magsim {

/// One on-board model = one loop of every run.
struct GridModel {
  std::string name;  ///< loop name and CSV cell: simplified_dipole, centered_dipole, degree_<N>, reference
  FieldSpec spec;    ///< a truncation of the truth's coefficient file (the truth itself for reference)
  int degree{0};     ///< spherical-harmonic degree flown; 0 for the simplified dipole (Eq. 15)
};

/// Defaults a study gives the grid keys.
struct ModelGridDefaults {
  std::string scenario;
  std::vector<std::string> epochs;
  std::vector<double> inclinations_deg;
  std::vector<double> raans_deg;
  std::vector<double> arg_latitudes_deg{0.0};
  int seeds{1};
};

struct ModelGridSpec {
  std::string scenario_path;
  std::string model;       ///< truth coefficient file (name or path); empty: the scenario's field.truth
  double duration_s{0.0};  ///< 0: the scenario's own [s]
  std::vector<std::string> epochs;
  std::vector<double> inclinations_deg;
  std::vector<double> raans_deg;
  std::vector<double> arg_latitudes_deg;
  int seeds{1};
  int first_seed{1};
  std::vector<GridModel> models;  ///< named models, then degrees ascending, then `reference`
  std::size_t variants{1};        ///< sensor variants (the study's), outermost grid index
};

/// Reads the grid keys of docs/studies.md (not rejecting unknown keys: the study reads its own
/// first). The models are resolved later, against the scenario's truth (BuildModelGrid).
ModelGridSpec ReadModelGridKeys(YamlReader& r, const ModelGridDefaults& defaults);

struct GridPoint {
  std::size_t index{0};  ///< position in ModelGrid::points (and in FlyModelGrid's result)
  std::size_t variant{0};
  std::size_t epoch{0}, inclination{0}, raan{0}, arg_latitude{0};  ///< indices into the spec's lists
  std::uint64_t seed{0};
  double beta_deg{0.0};  ///< Sun elevation above the orbit plane at the epoch (asin(n̂·ŝ)) [deg]
};

/// What one loop of one run measured (sim/engine/loop_metrics.hpp defines each figure).
struct GridLoopResult {
  std::string status;                  ///< ok | non_finite | rate_bound
  bool converged{false};
  double settle_time_s{0.0};           ///< NaN: never within the tolerance to the end
  double settling_time_s{0.0};         ///< last exit from the settling band; NaN: never settled
  double max_final_error_deg{0.0};     ///< max over the axes of |command − attitude| at the end; NaN if stopped
  double rms_error_after_settle_deg{0.0};  ///< NaN: never settled
  double effort_roll_yaw_Nms{0.0};     ///< ∫|τ_x| + |τ_z| dt applied
  double dipole_effort_Am2s{0.0};
  Penalties penalty;                   ///< against the reference loop (the reference: exactly 0)
  // Determination (NaN without an estimator that determines from vectors).
  double determination_rms_deg{0.0}, determination_max_deg{0.0};
  double determination_sunlit_rms_deg{0.0}, determination_eclipse_rms_deg{0.0};
  double eclipse_sample_fraction{0.0};  ///< control samples with ν < 0.5 / all
  double nees_in_band_fraction{0.0};
};

struct ModelGrid {
  ModelGridSpec spec;
  std::vector<ScenarioConfig> configs;  ///< per (variant, epoch, inclination, raan, arg_latitude), seed unset
  std::vector<GridPoint> points;        ///< variant, epoch, inclination, raan, arg_latitude, seed order (seed fastest)
  std::size_t ConfigIndex(const GridPoint& p) const;
};

/// Loads the scenario at every grid orbit and epoch, replaces its loops by one allocation loop per
/// model (ideal sensors stay as the scenario has them), applies `variant(config, v)` for each
/// sensor variant and checks every configuration (model files, validity) before anything runs.
/// Errors are located at the study key they come from (scenario, epochs, degrees, …).
ModelGrid BuildModelGrid(YamlReader& r, ModelGridSpec spec,
                         const std::function<void(ScenarioConfig&, std::size_t variant)>& variant = {});

/// Writes the grid's description into summary.json's results: scenario, truth model, duration and
/// step, run and loop counts, and the lists of epochs, inclinations, RAANs, starts and the seed count.
void WriteModelGridDescription(JsonWriter& j, const ModelGrid& grid);

/// Flies every point on `threads` threads (0: all cores); result[point][model].
std::vector<std::vector<GridLoopResult>> FlyModelGrid(const ModelGrid& grid, const std::string& label, int threads);

/// One run of the grid (what FlyModelGrid does per point; tests compare against it).
std::vector<GridLoopResult> FlyGridPoint(const ModelGrid& grid, const GridPoint& point);

/// The distribution of a per-loop figure of model `m` over the points `select` accepts, skipping
/// non-finite values (mc::Describe's contract); `count` of the result says how many were used.
mc::Distribution DescribeModel(const std::vector<std::vector<GridLoopResult>>& results, const ModelGrid& grid,
                               std::size_t m, const std::function<bool(const GridPoint&)>& select,
                               const std::function<double(const GridLoopResult&)>& figure);

/// Fraction of the selected runs in which model `m`'s loop `passes` (NaN without runs).
double ModelFraction(const std::vector<std::vector<GridLoopResult>>& results, const ModelGrid& grid, std::size_t m,
                     const std::function<bool(const GridPoint&)>& select,
                     const std::function<bool(const GridLoopResult&)>& passes);

}  // namespace magsim
