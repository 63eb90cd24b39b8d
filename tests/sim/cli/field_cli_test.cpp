// `magsim field` as a user runs it: the built binary through the shell (std::system), input and
// output files in a temporary directory.
//
// Truth sources: the interface of sim/cli/field_command.hpp and the project's error-message rule (errors name
// the input file and line, the CLI exits non-zero, --output is written only when every row is
// valid); for numbers, a direct library computation along an independent route (spherical
// components → GeocentricNedFromSpherical, not R_NE · B_E as the command does).
#include <cmath>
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

using magsim_test::CommandResult;
using magsim_test::ShellQuote;
using magsim_test::TempDir;

constexpr const char* kGeodeticHeader = "decimal_year,latitude_deg,longitude_deg,altitude_km";
constexpr const char* kGeocentricHeader = "decimal_year,latitude_deg,longitude_deg,radius_km";
constexpr const char* kOutputColumns =
    "north_nT,east_nT,down_nT,horizontal_nT,total_nT,inclination_deg,declination_deg";

// Explicit model paths keep the tests independent of MAGSIM_DATA_DIR and <repo>/data.
std::string ModelArg(const std::string& relative) { return "--model " + ShellQuote(magsim_test::DataFile(relative)); }

CommandResult RunField(const TempDir& dir, const std::string& args, const std::string& csv_text) {
  const std::string in = dir.Write("in_" + std::to_string(std::hash<std::string>{}(args + csv_text)) + ".csv", csv_text);
  return magsim_test::RunMagsim("field " + args + " --input " + ShellQuote(in), dir);
}

bool Contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(FieldCli, HelpMentionsTheOptions) {
  TempDir dir;
  const CommandResult r = magsim_test::RunMagsim("field --help", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "--model")) << r.out;
  EXPECT_TRUE(Contains(r.out, "--coords")) << r.out;
  EXPECT_TRUE(Contains(r.out, "--allow-outside-validity")) << r.out;
  EXPECT_TRUE(Contains(r.out, kGeodeticHeader)) << r.out;  // the footer documents the input format
  // --model is required.
  const CommandResult missing = magsim_test::RunMagsim("field", dir);
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_TRUE(Contains(missing.err + missing.out, "--model")) << missing.err;
}

TEST(FieldCli, BadRowNamesFileAndLine) {
  TempDir dir;
  const std::string good = "2020.5,10,20,400\n";
  struct Case {
    std::string bad_row;
    std::string rule;
  };
  for (const Case& c : {Case{"2020.5,abc,20,400", "latitude_deg = \"abc\": not a finite number"},
                        Case{"2020.5,95,20,400", "latitude_deg = 95: must be within [-90, 90]"},
                        Case{"2020.5,10,20", "expected 4 comma-separated values, found 3"},
                        Case{"2020.5,10,20,nan", "altitude_km = \"nan\": not a finite number"},
                        Case{"2020.5,10,20,-7000",
                             "altitude_km = -7000: must be within [-1000, 40000] km (height above the WGS-84 ellipsoid)"}}) {
    // Line 1 header, 2 good, 3 blank (skipped but counted), 4 the bad row, 5 good.
    const std::string csv = std::string(kGeodeticHeader) + "\n" + good + "\n" + c.bad_row + "\n" + good;
    const std::string in = dir.Write("bad.csv", csv);
    const std::string out = dir.File("out.csv");
    const CommandResult r = magsim_test::RunMagsim(
        "field " + ModelArg("igrf/IGRF14.SHC") + " --input " + ShellQuote(in) + " --output " + ShellQuote(out), dir);
    EXPECT_EQ(r.exit_code, 2) << c.bad_row;
    EXPECT_TRUE(Contains(r.err, in + ":4: " + c.rule)) << "stderr: " << r.err;
    // Nothing is left behind: neither the output nor its temporary (.tmp.<pid>) file.
    for (const auto& name : dir.Entries()) {
      EXPECT_EQ(name.rfind("out.csv", 0), std::string::npos) << "left behind: " << name;
    }
  }
}

TEST(FieldCli, WrongHeaderIsAnError) {
  TempDir dir;
  const std::string in = dir.Write("h.csv", "year,lat,lon,alt\n2020.5,10,20,400\n");
  const CommandResult r = magsim_test::RunMagsim("field " + ModelArg("igrf/IGRF14.SHC") + " --input " + ShellQuote(in), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, in + ":1: header")) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  // A geodetic header with --coords geocentric is also wrong.
  const std::string in2 = dir.Write("h2.csv", std::string(kGeodeticHeader) + "\n2020.5,10,20,7000\n");
  const CommandResult r2 = magsim_test::RunMagsim(
      "field --coords geocentric " + ModelArg("igrf/IGRF14.SHC") + " --input " + ShellQuote(in2), dir);
  EXPECT_EQ(r2.exit_code, 2);
  EXPECT_TRUE(Contains(r2.err, in2 + ":1: header")) << r2.err;
  // Empty input.
  const std::string in3 = dir.Write("empty.csv", "");
  const CommandResult r3 = magsim_test::RunMagsim("field " + ModelArg("igrf/IGRF14.SHC") + " --input " + ShellQuote(in3), dir);
  EXPECT_EQ(r3.exit_code, 2);
  EXPECT_TRUE(Contains(r3.err, in3 + ": empty input")) << r3.err;
}

TEST(FieldCli, SuccessfulRunWritesTheOutputAtomically) {
  TempDir dir;
  const std::string in = dir.Write("in.csv", std::string(kGeodeticHeader) + "\r\n2020.5,10,20,400\r\n2021,-45,200,0\r\n");
  const std::string out = dir.File("out.csv");
  const CommandResult r = magsim_test::RunMagsim(
      "field " + ModelArg("igrf/IGRF14.SHC") + " --input " + ShellQuote(in) + " --output " + ShellQuote(out), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const auto lines = magsim_test::NonEmptyLines(magsim_test::ReadText(out));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], std::string(kGeodeticHeader) + "," + kOutputColumns);
  EXPECT_EQ(lines[1].rfind("2020.5,10,20,400,", 0), 0u) << lines[1];  // input echoed
  for (const auto& name : dir.Entries()) {
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "left behind: " << name;
  }
  // stdin works too ("-" is the default).
  const CommandResult s = magsim_test::RunMagsim("field " + ModelArg("igrf/IGRF14.SHC"), dir, in);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(magsim_test::NonEmptyLines(s.out), lines);
}

TEST(FieldCli, GeocentricCoordinatesGiveGeocentricNed) {
  // Truth: independent route through the library — geocentric spherical position, FieldSpherical,
  // then N = −B_θ, E = B_φ, D = −B_r (docs/conventions.md). The CLI prints shortest-round-trip
  // doubles and computes R_NE(δ)·B_E; the two routes agree to a few ulps: 1e-9 nT (|B| ≤ 6e4 nT).
  TempDir dir;
  struct Pt {
    double year, lat_deg, lon_deg, radius_km;
  };
  const std::vector<Pt> pts = {{2025.5, 51.5, -0.1, 6871.2}, {2021.25, -33.0, 151.0, 7000.0},
                               {2029.9, 0.0, 0.0, 6371.2},   {2000.0, 89.5, 45.0, 8000.0}};
  std::string csv = std::string(kGeocentricHeader) + "\n";
  for (const auto& p : pts) {
    csv += std::to_string(p.year) + "," + std::to_string(p.lat_deg) + "," + std::to_string(p.lon_deg) + "," +
           std::to_string(p.radius_km) + "\n";
  }
  const CommandResult r = RunField(dir, "--coords geocentric " + ModelArg("igrf/IGRF14.SHC"), csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = magsim_test::NonEmptyLines(r.out);
  ASSERT_EQ(lines.size(), pts.size() + 1);
  EXPECT_EQ(lines[0], std::string(kGeocentricHeader) + "," + kOutputColumns);

  GeomagneticField field(LoadModel(magsim_test::DataFile("igrf/IGRF14.SHC")), FieldKind::kReference);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto c = magsim_test::SplitCsv(lines[i + 1]);
    ASSERT_EQ(c.size(), 11u);
    const Pt& p = pts[i];
    // The echoed input is what was parsed (std::to_string has 6 decimals, exact for these values).
    field.SetDecimalYear(std::stod(c[0]));
    const Eigen::Vector3d r_E =
        GeocentricToEcef({std::stod(c[1]) * kDegToRad, std::stod(c[2]) * kDegToRad, std::stod(c[3]) * 1000.0});
    EXPECT_NEAR(r_E.norm(), p.radius_km * 1000.0, 1e-6);
    const Eigen::Vector3d ned = GeocentricNedFromSpherical(field.evaluator().FieldSpherical(r_E)) * kNanoteslaPerTesla;
    EXPECT_NEAR(std::stod(c[4]), ned.x(), 1e-9) << lines[i + 1];
    EXPECT_NEAR(std::stod(c[5]), ned.y(), 1e-9) << lines[i + 1];
    EXPECT_NEAR(std::stod(c[6]), ned.z(), 1e-9) << lines[i + 1];
    EXPECT_NEAR(std::stod(c[8]), ned.norm(), 1e-9) << lines[i + 1];
    // And it is not the geodetic NED: away from the equator the two differ by ≥ 1 nT here.
    if (std::fabs(p.lat_deg) > 10.0 && std::fabs(p.lat_deg) < 80.0) {
      const GeodeticPosition g = EcefToGeodetic(r_E);
      const Eigen::Vector3d geodetic =
          R_NE(g.latitude_rad, g.longitude_rad) * field.FieldEcef(r_E) * kNanoteslaPerTesla;
      EXPECT_GT(std::fabs(geodetic.x() - ned.x()), 1.0) << lines[i + 1];
    }
  }
}

TEST(FieldCli, OutsideValidityIsAnErrorUnlessAllowed) {
  // Truth: docs/conventions.md "Time" (outside the window: error unless the user opts in, then a
  // warning) and field_command.hpp (every row validated before any output).
  TempDir dir;
  const std::string csv = std::string(kGeodeticHeader) + "\n2022.0,10,20,400\n2026.0,10,20,400\n";
  const CommandResult r = RunField(dir, ModelArg("wmm/WMM2020.COF"), csv);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "valid from 2020 to 2025")) << r.err;
  EXPECT_TRUE(Contains(r.err, ":3:")) << "the line of the offending row: " << r.err;
  EXPECT_TRUE(r.out.empty()) << "no partial output on stdout:\n" << r.out;

  const CommandResult ok = RunField(dir, ModelArg("wmm/WMM2020.COF") + " --allow-outside-validity", csv);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(Contains(ok.err, "warning")) << ok.err;
  EXPECT_EQ(magsim_test::NonEmptyLines(ok.out).size(), 3u) << ok.out;

  // The same through --output: no file, no temporary.
  const std::string in = dir.Write("late.csv", csv);
  const std::string out = dir.File("late_out.csv");
  const CommandResult f = magsim_test::RunMagsim(
      "field " + ModelArg("wmm/WMM2020.COF") + " --input " + ShellQuote(in) + " --output " + ShellQuote(out), dir);
  EXPECT_EQ(f.exit_code, 2);
  for (const auto& name : dir.Entries()) EXPECT_EQ(name.rfind("late_out.csv", 0), std::string::npos) << name;
}

TEST(FieldCli, BadOptionsAreErrors) {
  TempDir dir;
  const std::string csv = std::string(kGeodeticHeader) + "\n2022.0,10,20,400\n";
  EXPECT_NE(RunField(dir, ModelArg("igrf/IGRF14.SHC") + " --coords ecef", csv).exit_code, 0);
  EXPECT_NE(RunField(dir, ModelArg("igrf/IGRF14.SHC") + " --degree 14", csv).exit_code, 0);
  EXPECT_NE(RunField(dir, ModelArg("igrf/IGRF14.SHC") + " --kind hexapole", csv).exit_code, 0);
  EXPECT_NE(RunField(dir, ModelArg("igrf/IGRF14.SHC") + " --kind dipole --degree 3", csv).exit_code, 0);
  const CommandResult unknown = RunField(dir, "--model NOPE99", csv);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(Contains(unknown.err, "NOPE99")) << unknown.err;
  const CommandResult no_input = magsim_test::RunMagsim("field " + ModelArg("igrf/IGRF14.SHC") + " --input " +
                                                            ShellQuote(dir.File("absent.csv")),
                                                        dir);
  EXPECT_EQ(no_input.exit_code, 2);
  EXPECT_TRUE(Contains(no_input.err, dir.File("absent.csv"))) << no_input.err;
  // An --output in a directory that does not exist: the path and the system's reason.
  const std::string in = dir.Write("points.csv", csv);
  const std::string unwritable = dir.File("no_such_dir/out.csv");
  const CommandResult no_dir = magsim_test::RunMagsim(
      "field " + ModelArg("igrf/IGRF14.SHC") + " --input " + ShellQuote(in) + " --output " + ShellQuote(unwritable), dir);
  EXPECT_EQ(no_dir.exit_code, 2);
  EXPECT_TRUE(Contains(no_dir.err, unwritable + ": cannot create the output file: No such file or directory"))
      << no_dir.err;
  // A valid truncation runs.
  const CommandResult dipole = RunField(dir, ModelArg("igrf/IGRF14.SHC") + " --kind dipole", csv);
  EXPECT_EQ(dipole.exit_code, 0) << dipole.err;
}

}  // namespace
}  // namespace magsim
