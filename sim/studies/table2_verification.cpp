// Study `table2_verification` (paper Table 2): geodetic North/East/Down and |B| at London and
// (0°, 0°), 0 and 500 km above the WGS-84 ellipsoid, at 2014.0, from the degree-13 reference models
// (IGRF-12, IGRF-14) against WMM2010, with the paper's percentage difference 100 |X − X_WMM| / |X_WMM|.
#include <cmath>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "fieldmodels/frames.hpp"
#include "sim/studies/studies.hpp"
#include "sim/studies/study_config.hpp"

namespace magsim {
namespace {

struct Site {
  std::string name;
  double latitude_rad, longitude_rad;
};

}  // namespace

void RunTable2Verification(StudyRun& run) {
  YamlReader& r = run.config;
  const std::string epoch_default = "2014-01-01T00:00:00Z";
  StudyFieldConfig comparison = ReadStudyField(r, "WMM2010", epoch_default);
  std::vector<StudyFieldConfig> references;
  for (YamlReader& e : r.List("reference_models")) {
    references.push_back(ReadStudyField(e, "IGRF14", comparison.epoch_text));
    e.RejectUnknownKeys();
  }
  if (references.empty()) r.Fail("reference_models", "needs at least one {model: NAME}");
  std::vector<Site> sites;
  for (YamlReader& e : r.List("sites")) {
    const std::string name = e.RequiredString("name");
    const double lat = ReadBounded(e, "latitude_deg", 0.0, -90.0, 90.0);
    const double lon = ReadBounded(e, "longitude_deg", 0.0, -180.0, 360.0);
    e.RejectUnknownKeys();
    sites.push_back({name, lat * kDegToRad, lon * kDegToRad});
  }
  if (sites.empty()) r.Fail("sites", "needs at least one {name, latitude_deg, longitude_deg}");
  const std::vector<double> altitudes_km = ReadRange(r, "altitude_km", 0.0, 500.0, 500.0, -1.0, 40000.0);
  r.RejectUnknownKeys();

  CsvTable& table = run.output.Table(
      "table2.csv", {"site", "latitude_deg", "longitude_deg", "altitude_km", "model", "north_nT", "east_nT", "down_nT",
                     "total_nT", "north_diff_nT", "east_diff_nT", "down_diff_nT", "total_diff_nT",
                     "north_diff_percent", "east_diff_percent", "down_diff_percent", "total_diff_percent"});
  auto elements = [](const ModelSet& m, const Site& s, double altitude_km) -> Eigen::Vector4d {
    const Eigen::Vector3d r_E = GeodeticToEcef({s.latitude_rad, s.longitude_rad, altitude_km * 1000.0});
    const Eigen::Vector3d B_N = R_NE(s.latitude_rad, s.longitude_rad) * m.Truncation(FieldKind::kReference).FieldEcef(r_E);
    return Eigen::Vector4d(B_N.x(), B_N.y(), B_N.z(), B_N.norm()) * kNanoteslaPerTesla;
  };
  std::vector<double> max_abs_diff_nT(references.size(), 0.0), max_diff_percent(references.size(), 0.0);
  for (const Site& s : sites) {
    for (double h_km : altitudes_km) {
      const Eigen::Vector4d wmm = elements(*comparison.models, s, h_km);
      auto row = [&](const std::string& model, const Eigen::Vector4d& v) {
        const Eigen::Vector4d d = v - wmm;
        std::vector<CsvCell> cells = {s.name, s.latitude_rad * kRadToDeg, s.longitude_rad * kRadToDeg, h_km, model};
        for (int i = 0; i < 4; ++i) cells.emplace_back(v[i]);
        for (int i = 0; i < 4; ++i) cells.emplace_back(d[i]);
        for (int i = 0; i < 4; ++i) cells.emplace_back(100.0 * std::fabs(d[i]) / std::fabs(wmm[i]));
        table.AddRow(cells);
        return d;
      };
      row(comparison.model_name, wmm);
      for (std::size_t k = 0; k < references.size(); ++k) {
        const Eigen::Vector4d d = row(references[k].model_name, elements(*references[k].models, s, h_km));
        for (int i = 0; i < 4; ++i) {
          max_abs_diff_nT[k] = std::max(max_abs_diff_nT[k], std::fabs(d[i]));
          max_diff_percent[k] = std::max(max_diff_percent[k], 100.0 * std::fabs(d[i]) / std::fabs(wmm[i]));
        }
      }
    }
  }
  run.results.String("comparison_model", comparison.model_name);
  run.results.String("epoch", comparison.epoch_text);
  run.results.Number("decimal_year", comparison.models->decimal_year());
  run.results.BeginArray("references");
  for (std::size_t k = 0; k < references.size(); ++k) {
    run.results.BeginObject();
    run.results.String("model", references[k].model_name);
    run.results.Integer("degree", references[k].models->model().max_degree());
    run.results.Number("max_abs_diff_nT", max_abs_diff_nT[k]);
    run.results.Number("max_diff_percent", max_diff_percent[k]);
    run.results.EndObject();
  }
  run.results.EndArray();
}

}  // namespace magsim
