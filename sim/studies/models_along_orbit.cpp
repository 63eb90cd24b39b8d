// Study `models_along_orbit` (paper Figs. 2, 3, 5): over one orbit, the orbital-frame components
// and intensity of every paper model and the relative intensity error of each against the
// reference, for each configured inclination.
#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "sim/io/general_format.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {

void RunModelsAlongOrbit(StudyRun& run) {
  YamlReader& r = run.config;
  const StudyFieldConfig field = ReadStudyField(r, "IGRF12", "2016-01-01T00:00:00Z");
  const double altitude_km = ReadBounded(r, "altitude_km", 500.0, 0.0, 40000.0);
  const double raan_deg = ReadBounded(r, "raan_deg", 0.0, -360.0, 360.0);
  const double orbits = ReadBounded(r, "orbits", 1.0, 0.01, 100.0);
  const double step_s = ReadBounded(r, "step_s", 10.0, 0.01, 3600.0);
  std::vector<double> inclinations_deg;
  for (YamlReader& e : r.List("orbits_inclination")) {
    inclinations_deg.push_back(ReadBounded(e, "inclination_deg", 0.0, 0.0, 180.0));
    e.RejectUnknownKeys();
  }
  if (inclinations_deg.empty()) r.Fail("orbits_inclination", "needs at least one {inclination_deg: X}");
  r.RejectUnknownKeys();

  std::vector<std::string> columns = {"time_s", "arg_latitude_deg", "latitude_deg", "longitude_deg"};
  for (PaperModel m : kPaperModels) {
    const std::string n = PaperModelName(m);
    for (const char* c : {"_Bx_O_nT", "_By_O_nT", "_Bz_O_nT", "_total_nT", "_error_percent"}) columns.push_back(n + c);
  }
  run.results.BeginArray("orbits");
  for (double inc_deg : inclinations_deg) {
    const OrbitTrackSpec spec{altitude_km * 1000.0, inc_deg * kDegToRad, raan_deg * kDegToRad, 0.0, field.epoch};
    const double period_s = OrbitPeriod_s(spec);
    const OrbitTrack track =
        SampleOrbitTrack(spec, UniformTimes(step_s, StepsToCover(orbits * period_s, step_s) + 1));
    std::vector<std::vector<Eigen::Vector3d>> B;
    for (PaperModel m : kPaperModels) B.push_back(PaperModelAlongTrack_O(m, *field.models, track));
    const std::vector<Eigen::Vector3d>& B_ref = B.back();
    std::vector<std::vector<double>> err;
    for (const auto& b : B) err.push_back(RelativeIntensityErrorPercent(b, B_ref));

    CsvTable& table = run.output.Table("orbit_i" + FormatDouble(inc_deg) + ".csv", columns);
    for (std::size_t k = 0; k < track.size(); ++k) {
      const Eigen::Vector3d& p = track.r_E_m[k];
      std::vector<CsvCell> row = {track.time_s[k], track.arg_latitude_rad[k] * kRadToDeg,
                                  std::asin(p.z() / p.norm()) * kRadToDeg, std::atan2(p.y(), p.x()) * kRadToDeg};
      for (std::size_t i = 0; i < B.size(); ++i) {
        const Eigen::Vector3d b = B[i][k] * kNanoteslaPerTesla;
        row.insert(row.end(), {b.x(), b.y(), b.z(), b.norm(), err[i][k]});
      }
      table.AddRow(row);
    }
    run.results.BeginObject();
    run.results.Number("inclination_deg", inc_deg);
    run.results.String("file", table.file_name());
    run.results.Integer("samples", static_cast<long long>(track.size()));
    run.results.BeginObject("intensity_error_percent");
    for (std::size_t i = 0; i < B.size(); ++i) {
      const MeanMax s = MeanAndMax(err[i]);
      run.results.BeginObject(PaperModelName(kPaperModels[i]));
      run.results.Number("mean", s.mean);
      run.results.Number("max", s.max);
      run.results.EndObject();
    }
    run.results.EndObject();
    run.results.EndObject();
  }
  run.results.EndArray();
}

}  // namespace magsim
