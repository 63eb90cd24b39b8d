// Study `truncation` (Filipski & Varatharajoo, Sections 4-5, Figs. 2-8): a degree-12 model along a
// 540 km, 2° circular orbit against its own truncations to lower degrees. Per sample, the difference
// B_12 − B_N in the geocentric equatorial (inertial) frame I; per degree, the standard deviation of
// each component over the samples (their Fig. 7) and the amplitude error |B_12| − |B_N| in nT and in
// % of |B_12| (their Fig. 8).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "sim/io/general_format.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {
namespace {

struct Case {
  std::string name;
  std::string model_name;
  double decimal_year;
  std::shared_ptr<const ModelSet> models;
};

struct Sampling {
  double step_s;
  bool series;  // write the per-sample differences
};

Case ReadCase(YamlReader& e) {
  Case c;
  c.name = e.RequiredString("name");
  bool ok = !c.name.empty();
  for (char ch : c.name) ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_');
  e.Require(ok, "name", "must be a word of letters, digits and _ (it names the CSV files)");
  c.model_name = e.RequiredString("model");
  c.decimal_year = ReadBounded(e, "epoch_decimal_year", 2005.16, 1900.0, 2100.0);
  c.models = LoadStudyModels(e, c.model_name, e.String("data_dir", ""), c.decimal_year, "epoch_decimal_year");
  e.RejectUnknownKeys();
  return c;
}

double StandardDeviation(const std::vector<double>& v) {
  double mean = 0.0, sq = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (double x : v) sq += (x - mean) * (x - mean);
  return std::sqrt(sq / static_cast<double>(v.size()));
}

}  // namespace

void RunTruncation(StudyRun& run) {
  YamlReader& r = run.config;
  const double altitude_km = ReadBounded(r, "altitude_km", 540.0, 0.0, 40000.0);
  const double inclination_deg = ReadBounded(r, "inclination_deg", 2.0, 0.0, 180.0);
  const double raan_deg = ReadBounded(r, "raan_deg", 0.0, -360.0, 360.0);
  const double orbits = ReadBounded(r, "orbits", 1.0, 0.01, 100.0);
  const int truth_degree = ReadBoundedInteger(r, "truth_degree", 12, 1, kMaxDegree);
  const std::vector<double> degree_values = ReadRange(r, "degree", 4, 10, 2, 1, kMaxDegree);
  for (double d : degree_values) {
    if (d != std::floor(d) || d >= truth_degree) r.Fail("degree", "values must be integers below truth_degree");
  }
  std::vector<Sampling> samplings;
  for (YamlReader& e : r.List("sampling")) {
    samplings.push_back({ReadBounded(e, "step_s", 50.0, 0.01, 3600.0), e.Bool("series", false)});
    e.RejectUnknownKeys();
  }
  if (samplings.empty()) r.Fail("sampling", "needs at least one {step_s: S}");
  std::vector<Case> cases;
  for (YamlReader& e : r.List("cases")) {
    cases.push_back(ReadCase(e));
    if (cases.back().models->model().max_degree() < truth_degree) e.Fail("model", "has a lower degree than truth_degree");
  }
  if (cases.empty()) r.Fail("cases", "needs at least one {name, model, epoch_decimal_year}");
  r.RejectUnknownKeys();

  std::vector<int> degrees(degree_values.rbegin(), degree_values.rend());  // 10, 8, 6, 4 as in the paper
  CsvTable& stats = run.output.Table(
      "truncation_stats.csv",
      {"case", "model", "epoch_decimal_year", "step_s", "samples", "degree", "std_dBx_I_nT", "std_dBy_I_nT",
       "std_dBz_I_nT", "min_amplitude_diff_nT", "max_amplitude_diff_nT", "max_abs_amplitude_diff_nT",
       "max_amplitude_error_percent", "max_vector_diff_nT", "min_total_truth_nT", "max_total_truth_nT"});
  run.results.BeginArray("cases");
  for (const Case& c : cases) {
    const OrbitTrackSpec spec{altitude_km * 1000.0, inclination_deg * kDegToRad, raan_deg * kDegToRad, 0.0,
                              UtcFromDecimalYear(c.decimal_year)};
    const double period_s = OrbitPeriod_s(spec);
    for (const Sampling& s : samplings) {
      const OrbitTrack track =
          SampleOrbitTrack(spec, UniformTimes(s.step_s, StepsToCover(orbits * period_s, s.step_s) + 1));
      const auto B_truth_E = FieldAlongTrack_E(c.models->Truncation(FieldKind::kDegree, truth_degree), track);
      std::vector<Eigen::Vector3d> B_truth_I(track.size());
      for (std::size_t k = 0; k < track.size(); ++k) B_truth_I[k] = track.R_IE[k] * B_truth_E[k];
      std::vector<std::vector<Eigen::Vector3d>> dB_I;
      run.results.BeginObject();
      run.results.String("case", c.name);
      run.results.Number("step_s", s.step_s);
      run.results.Integer("samples", static_cast<long long>(track.size()));
      run.results.BeginArray("degrees");
      for (int n : degrees) {
        const auto B_E = FieldAlongTrack_E(c.models->Truncation(FieldKind::kDegree, n), track);
        std::vector<double> dx, dy, dz;
        double lo = INFINITY, hi = -INFINITY, worst_pct = 0.0, worst_vec = 0.0, tmin = INFINITY, tmax = 0.0;
        dB_I.emplace_back(track.size());
        for (std::size_t k = 0; k < track.size(); ++k) {
          const Eigen::Vector3d d = B_truth_I[k] - track.R_IE[k] * B_E[k];
          dB_I.back()[k] = d;
          dx.push_back(d.x());
          dy.push_back(d.y());
          dz.push_back(d.z());
          const double truth = B_truth_I[k].norm(), amp = truth - B_E[k].norm();
          lo = std::min(lo, amp);
          hi = std::max(hi, amp);
          worst_pct = std::max(worst_pct, 100.0 * std::fabs(amp) / truth);
          worst_vec = std::max(worst_vec, d.norm());
          tmin = std::min(tmin, truth);
          tmax = std::max(tmax, truth);
        }
        const double k = kNanoteslaPerTesla;
        const double worst_abs = std::max(-lo, hi);
        const double std_x = StandardDeviation(dx) * k, std_y = StandardDeviation(dy) * k,
                     std_z = StandardDeviation(dz) * k;
        stats.AddRow({c.name, c.model_name, c.decimal_year, s.step_s, static_cast<int>(track.size()), n, std_x, std_y,
                      std_z, lo * k, hi * k, worst_abs * k, worst_pct, worst_vec * k, tmin * k, tmax * k});
        run.results.BeginObject();
        run.results.Integer("degree", n);
        run.results.Numbers("std_dB_I_nT", {std_x, std_y, std_z});
        run.results.Number("min_amplitude_diff_nT", lo * k);
        run.results.Number("max_amplitude_diff_nT", hi * k);
        run.results.Number("max_amplitude_error_percent", worst_pct);
        run.results.EndObject();
      }
      run.results.EndArray();
      run.results.EndObject();
      if (!s.series) continue;
      std::vector<std::string> columns = {"time_s", "Bx_I_nT", "By_I_nT", "Bz_I_nT", "total_nT"};
      for (int n : degrees) {
        for (const char* a : {"_dBx_I_nT", "_dBy_I_nT", "_dBz_I_nT"}) columns.push_back("deg" + std::to_string(n) + a);
      }
      CsvTable& series = run.output.Table(c.name + "_step" + FormatDouble(s.step_s) + "s.csv", columns);
      for (std::size_t k = 0; k < track.size(); ++k) {
        const Eigen::Vector3d b = B_truth_I[k] * kNanoteslaPerTesla;
        std::vector<CsvCell> row = {track.time_s[k], b.x(), b.y(), b.z(), b.norm()};
        for (const auto& d : dB_I) {
          row.insert(row.end(), {d[k].x() * kNanoteslaPerTesla, d[k].y() * kNanoteslaPerTesla, d[k].z() * kNanoteslaPerTesla});
        }
        series.AddRow(row);
      }
    }
  }
  run.results.EndArray();
}

}  // namespace magsim
