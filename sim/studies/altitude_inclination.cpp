// Study `altitude_inclination` (paper Figs. 10-12): on an altitude × inclination grid, the
// reference intensity and the simplified-dipole (Eq. 15) relative intensity error at fixed
// fractions of each orbit's period (the paper's 1/5, 2/5 and 4/5), all orbits starting at the
// ascending node at the same epoch.
#include <cmath>
#include <vector>

#include "core/constants.hpp"
#include "sim/io/general_format.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {

void RunAltitudeInclination(StudyRun& run) {
  YamlReader& r = run.config;
  const StudyFieldConfig field = ReadStudyField(r, "IGRF12", "2016-01-01T00:00:00Z");
  const double raan_deg = ReadBounded(r, "raan_deg", 0.0, -360.0, 360.0);
  const std::vector<double> altitudes_km = ReadRange(r, "altitude_km", 0.0, 2000.0, 50.0, 0.0, 40000.0);
  const std::vector<double> inclinations_deg = ReadRange(r, "inclination_deg", 0.0, 90.0, 5.0, 0.0, 180.0);
  std::vector<double> fractions;
  for (YamlReader& e : r.List("period_fractions")) {
    fractions.push_back(ReadBounded(e, "fraction", 0.2, 0.0, 1.0));
    e.RejectUnknownKeys();
  }
  if (fractions.empty()) r.Fail("period_fractions", "needs at least one {fraction: F}");
  r.RejectUnknownKeys();

  run.results.BeginArray("snapshots");
  for (double f : fractions) {
    CsvTable& table = run.output.Table("grid_f" + FormatDouble(f) + ".csv",
                                       {"altitude_km", "inclination_deg", "time_s", "reference_total_nT",
                                        "simplified_dipole_total_nT", "simplified_dipole_error_percent"});
    double worst = 0.0, worst_h = 0.0, worst_i = 0.0, sum = 0.0;
    for (double h_km : altitudes_km) {
      for (double i_deg : inclinations_deg) {
        const OrbitTrackSpec spec{h_km * 1000.0, i_deg * kDegToRad, raan_deg * kDegToRad, 0.0, field.epoch};
        const double t = f * OrbitPeriod_s(spec);
        const OrbitTrack track = SampleOrbitTrack(spec, std::vector<double>{t});
        const double ref = PaperModelAlongTrack_O(PaperModel::kReference, *field.models, track)[0].norm();
        const double sd = PaperModelAlongTrack_O(PaperModel::kSimplifiedDipole, *field.models, track)[0].norm();
        const double err = 100.0 * std::fabs(sd - ref) / ref;
        sum += err;
        if (err > worst) {
          worst = err;
          worst_h = h_km;
          worst_i = i_deg;
        }
        table.AddRow({h_km, i_deg, t, ref * kNanoteslaPerTesla, sd * kNanoteslaPerTesla, err});
      }
    }
    run.results.BeginObject();
    run.results.Number("period_fraction", f);
    run.results.String("file", table.file_name());
    run.results.Number("mean_error_percent", sum / static_cast<double>(table.rows()));
    run.results.Number("max_error_percent", worst);
    run.results.Number("max_error_altitude_km", worst_h);
    run.results.Number("max_error_inclination_deg", worst_i);
    run.results.EndObject();
  }
  run.results.EndArray();
}

}  // namespace magsim
