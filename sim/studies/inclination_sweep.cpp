// Study `inclination_sweep` (paper Fig. 7 and Table 3): circular orbits at one altitude over many
// orbital periods, inclination swept; the mean and maximum relative intensity error of each paper
// model against the reference (the full-degree file) per inclination.
#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {

void RunInclinationSweep(StudyRun& run) {
  YamlReader& r = run.config;
  const StudyFieldConfig field = ReadStudyField(r, "IGRF12", "2016-01-01T00:00:00Z");
  const double altitude_km = ReadBounded(r, "altitude_km", 500.0, 0.0, 40000.0);
  const double orbits = ReadBounded(r, "orbits", 30.0, 0.01, 1000.0);
  const double step_s = ReadBounded(r, "step_s", 10.0, 0.01, 3600.0);
  const double raan_deg = ReadBounded(r, "raan_deg", 0.0, -360.0, 360.0);
  const std::vector<double> inclinations_deg = ReadRange(r, "inclination_deg", 0.0, 180.0, 10.0, 0.0, 180.0);
  r.RejectUnknownKeys();

  std::vector<std::string> columns = {"inclination_deg"};
  for (PaperModel m : kPaperModels) {
    columns.push_back(PaperModelName(m) + "_mean_error_percent");
    columns.push_back(PaperModelName(m) + "_max_error_percent");
  }
  CsvTable& table = run.output.Table("inclination_sweep.csv", columns);
  std::vector<std::vector<MeanMax>> stats(std::size(kPaperModels));
  std::size_t samples = 0;
  for (double inc_deg : inclinations_deg) {
    OrbitTrackSpec spec{altitude_km * 1000.0, inc_deg * kDegToRad, raan_deg * kDegToRad, 0.0, field.epoch};
    const double period_s = OrbitPeriod_s(spec);
    const OrbitTrack track =
        SampleOrbitTrack(spec, UniformTimes(step_s, StepsToCover(orbits * period_s, step_s)));
    samples = track.size();
    std::vector<std::vector<Eigen::Vector3d>> B;
    for (PaperModel m : kPaperModels) B.push_back(PaperModelAlongTrack_O(m, *field.models, track));
    const std::vector<Eigen::Vector3d>& B_ref = B.back();  // kPaperModels ends with the reference
    std::vector<CsvCell> row = {inc_deg};
    for (std::size_t i = 0; i < std::size(kPaperModels); ++i) {
      const MeanMax s = MeanAndMax(RelativeIntensityErrorPercent(B[i], B_ref));
      stats[i].push_back(s);
      row.emplace_back(s.mean);
      row.emplace_back(s.max);
    }
    table.AddRow(row);
  }
  run.results.String("model", field.model_name);
  run.results.String("epoch", field.epoch_text);
  run.results.Number("altitude_km", altitude_km);
  run.results.Number("orbits", orbits);
  run.results.Number("step_s", step_s);
  run.results.Integer("samples_per_inclination", static_cast<long long>(samples));
  run.results.Numbers("inclination_deg", inclinations_deg);
  run.results.BeginObject("models");
  for (std::size_t i = 0; i < std::size(kPaperModels); ++i) {
    std::vector<double> mean, max;
    for (const MeanMax& s : stats[i]) {
      mean.push_back(s.mean);
      max.push_back(s.max);
    }
    run.results.BeginObject(PaperModelName(kPaperModels[i]));
    run.results.Numbers("mean_error_percent", mean);
    run.results.Numbers("max_error_percent", max);
    run.results.EndObject();
  }
  run.results.EndObject();
}

}  // namespace magsim
