// Study `altitude_sweep` (paper Figs. 8-9): for circular orbits of one inclination at altitudes
// 0…2000 km, the mean intensity of every paper model and the mean and maximum relative intensity
// error against the reference over the configured number of orbits.
#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {

void RunAltitudeSweep(StudyRun& run) {
  YamlReader& r = run.config;
  const StudyFieldConfig field = ReadStudyField(r, "IGRF12", "2016-01-01T00:00:00Z");
  const double inclination_deg = ReadBounded(r, "inclination_deg", 60.0, 0.0, 180.0);
  const double raan_deg = ReadBounded(r, "raan_deg", 0.0, -360.0, 360.0);
  const double orbits = ReadBounded(r, "orbits", 1.0, 0.01, 1000.0);
  const int samples_per_orbit = ReadBoundedInteger(r, "samples_per_orbit", 600, 2, 1000000);
  const std::vector<double> altitudes_km = ReadRange(r, "altitude_km", 0.0, 2000.0, 50.0, 0.0, 40000.0);
  r.RejectUnknownKeys();

  std::vector<std::string> columns = {"altitude_km"};
  for (PaperModel m : kPaperModels) {
    const std::string n = PaperModelName(m);
    for (const char* c : {"_mean_total_nT", "_mean_error_percent", "_max_error_percent"}) columns.push_back(n + c);
  }
  CsvTable& table = run.output.Table("altitude_sweep.csv", columns);
  const std::size_t count = static_cast<std::size_t>(std::ceil(orbits * samples_per_orbit));
  std::vector<std::vector<double>> mean_error(std::size(kPaperModels));
  for (double h_km : altitudes_km) {
    const OrbitTrackSpec spec{h_km * 1000.0, inclination_deg * kDegToRad, raan_deg * kDegToRad, 0.0, field.epoch};
    const double period_s = OrbitPeriod_s(spec);
    const OrbitTrack track = SampleOrbitTrack(spec, UniformTimes(period_s / samples_per_orbit, count));
    std::vector<std::vector<Eigen::Vector3d>> B;
    for (PaperModel m : kPaperModels) B.push_back(PaperModelAlongTrack_O(m, *field.models, track));
    const std::vector<Eigen::Vector3d>& B_ref = B.back();  // kPaperModels ends with the reference
    std::vector<CsvCell> row = {h_km};
    for (std::size_t i = 0; i < std::size(kPaperModels); ++i) {
      double total = 0.0;
      for (const auto& b : B[i]) total += b.norm();
      const MeanMax e = MeanAndMax(RelativeIntensityErrorPercent(B[i], B_ref));
      mean_error[i].push_back(e.mean);
      row.insert(row.end(), {total / static_cast<double>(B[i].size()) * kNanoteslaPerTesla, e.mean, e.max});
    }
    table.AddRow(row);
  }
  run.results.Number("inclination_deg", inclination_deg);
  run.results.Integer("samples_per_altitude", static_cast<long long>(count));
  run.results.Numbers("altitude_km", altitudes_km);
  run.results.BeginObject("mean_error_percent");
  for (std::size_t i = 0; i < std::size(kPaperModels); ++i) run.results.Numbers(PaperModelName(kPaperModels[i]), mean_error[i]);
  run.results.EndObject();
}

}  // namespace magsim
