// Official WMM test values through the library API and through `magsim field`.
//
// Truth source: the official WMM2015 and WMM2020 test values published by NOAA NCEI / BGS with the
// models (WMM technical reports, "test values" tables), stored in
// tests/data/wmm_official.csv (provenance in tests/data/README.md): geodetic WGS-84 inputs (height above the ellipsoid),
// X north, Y east, Z down, H, F in nT printed to 0.1 nT, I and D in degrees printed to 0.01°.
// The WMM2015 values belong to the original WMM2015 release (wmm/WMM2015.COF), not to WMM2015v2.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "fieldmodels/field_model.hpp"
#include "fieldmodels/frames.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "tests/support/test_support.hpp"

namespace magsim {
namespace {

using magsim_test::DataFile;

// Printed resolution 0.1 nT → rounding error up to 0.05 nT; 0.01 nT margin for the evaluation.
constexpr double kTolField_nT = 0.06;
// Printed resolution 0.01° → rounding error up to 0.005°; 0.001° margin.
constexpr double kTolAngle_deg = 0.006;
// The file holds 12 WMM2015 and 20 WMM2020 rows; a count check keeps a parse slip from skipping rows.
constexpr std::size_t kExpectedRows = 32;

struct OfficialRow {
  int line{0};  // line in the CSV (for messages)
  std::string model;
  double year{}, height_km{}, lat_deg{}, lon_deg{};
  double X_nT{}, Y_nT{}, Z_nT{}, H_nT{}, F_nT{}, I_deg{}, D_deg{};
};

std::vector<OfficialRow> ReadOfficialRows() {
  const auto lines = magsim_test::SplitLinesKeepEnds(magsim_test::ReadText(magsim_test::TestDataFile("wmm_official.csv")));
  std::vector<OfficialRow> rows;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string line = lines[i];
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const auto c = magsim_test::SplitCsv(line);
    if (c.size() != 12) throw std::runtime_error("wmm_official.csv line " + std::to_string(i + 1) + ": not 12 columns");
    OfficialRow r;
    r.line = static_cast<int>(i) + 1;
    r.model = c[0];
    double* v[11] = {&r.year, &r.height_km, &r.lat_deg, &r.lon_deg, &r.X_nT, &r.Y_nT,
                     &r.Z_nT, &r.H_nT,      &r.F_nT,    &r.I_deg,   &r.D_deg};
    for (int k = 0; k < 11; ++k) *v[k] = std::stod(c[k + 1]);
    rows.push_back(r);
  }
  return rows;
}

std::string ModelPath(const std::string& model) {
  if (model == "WMM2015") return DataFile("wmm/WMM2015.COF");
  if (model == "WMM2020") return DataFile("wmm/WMM2020.COF");
  throw std::runtime_error("unexpected model " + model);
}

// Signed angle difference wrapped to (−180, 180] (declinations near ±180° would otherwise jump).
double AngleDiff_deg(double a, double b) { return std::remainder(a - b, 360.0); }

// Largest |error| per quantity, for the report.
struct WorstErrors {
  double X{0}, Y{0}, Z{0}, H{0}, F{0}, I{0}, D{0};
  void Print(const std::string& label) const {
    std::printf("[%s] worst |dX|=%.4f |dY|=%.4f |dZ|=%.4f |dH|=%.4f |dF|=%.4f nT  |dI|=%.5f |dD|=%.5f deg\n",
                label.c_str(), X, Y, Z, H, F, I, D);
  }
};

// Compares one computed row with the official one; records the worst errors.
void ExpectRowMatches(const OfficialRow& row, double N_nT, double E_nT, double D_nT, double H_nT, double F_nT,
                      double incl_deg, double decl_deg, WorstErrors& worst) {
  SCOPED_TRACE("wmm_official.csv:" + std::to_string(row.line) + " " + row.model + " " + std::to_string(row.year));
  EXPECT_NEAR(N_nT, row.X_nT, kTolField_nT);
  EXPECT_NEAR(E_nT, row.Y_nT, kTolField_nT);
  EXPECT_NEAR(D_nT, row.Z_nT, kTolField_nT);
  EXPECT_NEAR(H_nT, row.H_nT, kTolField_nT);
  EXPECT_NEAR(F_nT, row.F_nT, kTolField_nT);
  EXPECT_NEAR(incl_deg, row.I_deg, kTolAngle_deg);
  EXPECT_NEAR(AngleDiff_deg(decl_deg, row.D_deg), 0.0, kTolAngle_deg);
  worst.X = std::max(worst.X, std::fabs(N_nT - row.X_nT));
  worst.Y = std::max(worst.Y, std::fabs(E_nT - row.Y_nT));
  worst.Z = std::max(worst.Z, std::fabs(D_nT - row.Z_nT));
  worst.H = std::max(worst.H, std::fabs(H_nT - row.H_nT));
  worst.F = std::max(worst.F, std::fabs(F_nT - row.F_nT));
  worst.I = std::max(worst.I, std::fabs(incl_deg - row.I_deg));
  worst.D = std::max(worst.D, std::fabs(AngleDiff_deg(decl_deg, row.D_deg)));
}

TEST(FieldWmmOfficial, FileHasAllRows) {
  // Truth: the published tables (12 WMM2015 rows, 20 WMM2020 rows).
  const auto rows = ReadOfficialRows();
  ASSERT_EQ(rows.size(), kExpectedRows);
  EXPECT_EQ(std::count_if(rows.begin(), rows.end(), [](const auto& r) { return r.model == "WMM2015"; }), 12);
  EXPECT_EQ(std::count_if(rows.begin(), rows.end(), [](const auto& r) { return r.model == "WMM2020"; }), 20);
}

TEST(FieldWmmOfficial, EveryRowThroughApi) {
  // Truth: official test values. Path: GeomagneticField (full model) at the decimal year,
  // GeodeticToEcef (WGS-84), R_NE at the geodetic latitude (geodetic NED), ElementsFromNed.
  const auto rows = ReadOfficialRows();
  ASSERT_EQ(rows.size(), kExpectedRows);
  WorstErrors worst;
  for (const auto& row : rows) {
    GeomagneticField field(LoadModel(ModelPath(row.model)), FieldKind::kReference);
    field.SetDecimalYear(row.year);
    const double lat = row.lat_deg * kDegToRad, lon = row.lon_deg * kDegToRad;
    const Eigen::Vector3d r_E = GeodeticToEcef({lat, lon, row.height_km * 1000.0});
    const Eigen::Vector3d B_N = R_NE(lat, lon) * field.FieldEcef(r_E);
    const MagneticElements e = ElementsFromNed(B_N);
    ExpectRowMatches(row, B_N.x() * kNanoteslaPerTesla, B_N.y() * kNanoteslaPerTesla, B_N.z() * kNanoteslaPerTesla,
                     e.horizontal_T * kNanoteslaPerTesla, e.total_T * kNanoteslaPerTesla, e.inclination_rad * kRadToDeg,
                     e.declination_rad * kRadToDeg, worst);
  }
  worst.Print("API");
}

TEST(FieldWmmOfficial, EveryRowThroughMagsimField) {
  // Truth: official test values. Path: the `magsim field` binary, CSV in (geodetic) → CSV out,
  // one invocation per model file.
  const auto rows = ReadOfficialRows();
  ASSERT_EQ(rows.size(), kExpectedRows);
  magsim_test::TempDir dir;
  WorstErrors worst;
  for (const std::string model : {"WMM2015", "WMM2020"}) {
    std::vector<OfficialRow> mine;
    std::string csv = "decimal_year,latitude_deg,longitude_deg,altitude_km\n";
    for (const auto& r : rows) {
      if (r.model != model) continue;
      mine.push_back(r);
      char buf[200];
      std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g\n", r.year, r.lat_deg, r.lon_deg, r.height_km);
      csv += buf;
    }
    const std::string in = dir.Write(model + "_in.csv", csv);
    const std::string out = dir.File(model + "_out.csv");
    const auto res = magsim_test::RunMagsim("field --model " + magsim_test::ShellQuote(ModelPath(model)) + " --input " +
                                                magsim_test::ShellQuote(in) + " --output " + magsim_test::ShellQuote(out),
                                            dir);
    ASSERT_EQ(res.exit_code, 0) << res.err;
    const auto lines = magsim_test::NonEmptyLines(magsim_test::ReadText(out));
    ASSERT_EQ(lines.size(), mine.size() + 1);
    EXPECT_EQ(lines[0],
              "decimal_year,latitude_deg,longitude_deg,altitude_km,north_nT,east_nT,down_nT,horizontal_nT,total_nT,"
              "inclination_deg,declination_deg");
    for (std::size_t i = 0; i < mine.size(); ++i) {
      const auto c = magsim_test::SplitCsv(lines[i + 1]);
      ASSERT_EQ(c.size(), 11u) << lines[i + 1];
      // The input columns are echoed.
      EXPECT_DOUBLE_EQ(std::stod(c[0]), mine[i].year);
      EXPECT_DOUBLE_EQ(std::stod(c[1]), mine[i].lat_deg);
      EXPECT_DOUBLE_EQ(std::stod(c[2]), mine[i].lon_deg);
      EXPECT_DOUBLE_EQ(std::stod(c[3]), mine[i].height_km);
      ExpectRowMatches(mine[i], std::stod(c[4]), std::stod(c[5]), std::stod(c[6]), std::stod(c[7]), std::stod(c[8]),
                       std::stod(c[9]), std::stod(c[10]), worst);
    }
  }
  worst.Print("CLI");
}

}  // namespace
}  // namespace magsim
