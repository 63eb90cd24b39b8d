// Study `degree_cost`: the accuracy a truncation buys against its evaluation time (both papers'
// accuracy-vs-computation trade). For each degree, the intensity error along an orbit against the
// full-degree model, and the measured time of one evaluation with the same evaluator that
// bench/field_bench.cpp times: single-point FieldEcef and the batch API, best of `timing_repeats`
// passes over the orbit's points (wall clock, this machine, so the numbers vary between runs).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"
#include "environment/truncation_error.hpp"

namespace magsim {
namespace {

template <typename F>
double BestSecondsOf(int repeats, F&& pass) {
  double best = INFINITY;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    pass();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace

void RunDegreeCost(StudyRun& run) {
  YamlReader& r = run.config;
  const StudyFieldConfig field = ReadStudyField(r, "IGRF14", "2025-01-01T00:00:00Z");
  const double altitude_km = ReadBounded(r, "altitude_km", 500.0, 0.0, 40000.0);
  const double inclination_deg = ReadBounded(r, "inclination_deg", 60.0, 0.0, 180.0);
  const double raan_deg = ReadBounded(r, "raan_deg", 0.0, -360.0, 360.0);
  const double orbits = ReadBounded(r, "orbits", 15.0, 0.01, 1000.0);
  const double step_s = ReadBounded(r, "step_s", 10.0, 0.01, 3600.0);
  const int repeats = ReadBoundedInteger(r, "timing_repeats", 5, 1, 1000);
  const int max_degree = field.models->model().max_degree();
  const std::vector<double> degree_values = ReadRange(r, "degree", 1, max_degree, 1, 1, max_degree);
  for (double d : degree_values) {
    if (d != std::floor(d)) r.Fail("degree", "values must be integers");
  }
  r.RejectUnknownKeys();

  const OrbitTrackSpec spec{altitude_km * 1000.0, inclination_deg * kDegToRad, raan_deg * kDegToRad, 0.0, field.epoch};
  const double period_s = OrbitPeriod_s(spec);
  const OrbitTrack track =
      SampleOrbitTrack(spec, UniformTimes(step_s, StepsToCover(orbits * period_s, step_s)));
  const std::vector<int> degrees(degree_values.begin(), degree_values.end());
  const std::vector<TruncationErrors> errors = TruncationErrorsAlongTrack(*field.models, track, max_degree, degrees);

  CsvTable& table = run.output.Table(
      "degree_cost.csv", {"degree", "mean_intensity_error_percent", "max_intensity_error_percent",
                          "max_intensity_error_nT", "max_vector_error_nT", "single_ns_per_eval", "batch_ns_per_eval"});
  std::vector<double> single_ns, batch_ns;
  std::vector<Eigen::Vector3d> B(track.size());
  for (const TruncationErrors& e : errors) {
    const GeomagneticField& f = field.models->Truncation(FieldKind::kDegree, e.degree);
    double sink = 0.0;  // keeps the single-point results alive
    const double single = BestSecondsOf(repeats, [&] {
      for (const auto& p : track.r_E_m) sink += f.FieldEcef(p).x();
    });
    const double batch = BestSecondsOf(repeats, [&] { f.FieldEcefBatch(track.r_E_m, B); });
    if (!std::isfinite(sink + B[0].x())) r.Fail("model", "gave a non-finite field");
    const double n = static_cast<double>(track.size());
    single_ns.push_back(single / n * 1e9);
    batch_ns.push_back(batch / n * 1e9);
    table.AddRow({e.degree, e.mean_intensity_error_percent, e.max_intensity_error_percent,
                  e.max_intensity_error_T * kNanoteslaPerTesla, e.max_vector_error_T * kNanoteslaPerTesla,
                  single_ns.back(), batch_ns.back()});
  }
  run.results.String("model", field.model_name);
  run.results.String("epoch", field.epoch_text);
  run.results.Integer("samples", static_cast<long long>(track.size()));
  std::vector<double> mean, max, vec;
  for (const TruncationErrors& e : errors) {
    mean.push_back(e.mean_intensity_error_percent);
    max.push_back(e.max_intensity_error_percent);
    vec.push_back(e.max_vector_error_T * kNanoteslaPerTesla);
  }
  run.results.Numbers("degree", degree_values);
  run.results.Numbers("mean_intensity_error_percent", mean);
  run.results.Numbers("max_intensity_error_percent", max);
  run.results.Numbers("max_vector_error_nT", vec);
  run.results.Numbers("single_ns_per_eval", single_ns);
  run.results.Numbers("batch_ns_per_eval", batch_ns);
}

}  // namespace magsim
