// The orbit section and `magsim orbit` through the built binary. Truth: the CLI and key contract of
// the README ("Orbits"); the closed forms |r| = a(1 ∓ e) at perigee/apogee of the Keplerian
// orbit's starting state; the WGS-84 height of a 500 km circular orbit over the equator (exactly
// 500 km, the radius being 6378.137 km + altitude); today's circular run for the keplerian orbit
// with e = 0 and J2 off at the same elements (same initial state; logs within the RK4 error).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using magsim_test::RunMagsim;
using magsim_test::ShellQuote;
const std::string kPaperConfig = std::string(MAGSIM_SOURCE_DIR) + "/configs/paper_maneuver.yaml";
const std::string kLine1 = "1 28057U 03049A   06177.78615833  .00000060  00000-0  35940-4 0  1836";
const std::string kLine2 = "2 28057  98.4283 247.6961 0000884  88.1964 271.9322 14.35478080140550";

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(OrbitCli, WritesTheHeaderWithUnitsAndOneRowPerInterval) {
  const magsim_test::TempDir dir;
  const fs::path out = dir.path() / "orbit.csv";
  const auto r = RunMagsim("orbit " + ShellQuote(kPaperConfig) + " --set duration_s=600 --set orbit.sun_synchronous=false"
                               " --set orbit.inclination_deg=0 --interval-s 60 --output " + ShellQuote(out.string()),
                           dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(Read(out));
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "time_s,utc,x_I_km,y_I_km,z_I_km,vx_I_km_s,vy_I_km_s,vz_I_km_s,x_E_km,y_E_km,z_E_km,vx_E_km_s,vy_E_km_s,"
            "vz_E_km_s,latitude_deg,longitude_deg,altitude_km");
  int rows = 0;
  while (std::getline(csv, row)) {
    ++rows;
    const double altitude_km = std::stod(row.substr(row.rfind(',') + 1));
    EXPECT_NEAR(altitude_km, 500.0, 1e-6) << row;  // equatorial circular orbit: height = altitude
  }
  EXPECT_EQ(rows, 11);
}

TEST(OrbitCli, KeplerianStartsAtPerigeeAndTleRuns) {
  const magsim_test::TempDir dir;
  const auto r = RunMagsim("orbit " + ShellQuote(kPaperConfig) + " --set duration_s=60 --interval-s 60 --set " +
                               ShellQuote("orbit={type: keplerian, semi_major_axis_km: 7000, eccentricity: 0.01, "
                                          "inclination_deg: 50, true_anomaly_deg: 0}"),
                           dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(r.out);
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  std::vector<double> v;
  std::istringstream fields(row);
  std::string f;
  while (std::getline(fields, f, ',')) v.push_back(f.find('T') != std::string::npos ? 0.0 : std::stod(f));
  EXPECT_NEAR(std::hypot(v[2], v[3], v[4]), 7000.0 * 0.99, 1e-9);  // r = a (1 − e) at ν = 0
  const auto tle = RunMagsim("orbit " + ShellQuote(kPaperConfig) + " --set duration_s=600 --set epoch=2006-06-27 --set " +
                                 ShellQuote("orbit={type: tle, tle: ['" + kLine1 + "', '" + kLine2 + "']}"),
                             dir);
  EXPECT_EQ(tle.exit_code, 0) << tle.err;
}

TEST(OrbitCli, BadOrbitKeysAndLinesExitWith2AndWriteNothing) {
  const magsim_test::TempDir dir;
  const fs::path out = dir.path() / "out";
  std::string bad_checksum = kLine1;
  bad_checksum[68] = '0';
  const std::pair<std::string, std::string> cases[] = {
      {"orbit={type: keplerian, altitude_km: 500, eccentricity: 1.2, inclination_deg: 10}", "orbit.eccentricity"},
      {"orbit={type: keplerian, altitude_km: 500, semi_major_axis_km: 7000, inclination_deg: 10}", "exactly one of"},
      {"orbit={type: keplerian, altitude_km: 500, inclination_deg: 10, arg_latitude_deg: 3}", "orbit.arg_latitude_deg"},
      {"orbit={type: tle, tle: ['" + bad_checksum + "', '" + kLine2 + "']}", "line 1: TLE line 1 checksum"},
      {"orbit={type: tle, tle: ['" + kLine1.substr(0, 60) + "', '" + kLine2 + "']}", "has 60 characters"},
      {"orbit={type: tle, tle_file: no_such.tle}", "cannot open the TLE file"},
      {"orbit={type: tle, tle_file: leo_sample.tle}", "orbit.tle_name"},
      {"orbit={type: tle, tle_file: leo_sample.tle, tle_name: NOPE}", "no entry of that name"},
  };
  for (const auto& [set, expected] : cases) {
    for (const std::string command : {"orbit", "run"}) {
      const auto r = RunMagsim(command + " " + ShellQuote(kPaperConfig) + " --set " + ShellQuote(set) +
                                   " --output " + ShellQuote(out.string()),
                               dir);
      EXPECT_EQ(r.exit_code, 2) << set;
      EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists(out)) << set;
    }
  }
  // A decayed orbit: the verification set's 28872 decays 55 min after its epoch (SGP4 error 6);
  // its checksums are wrong in the set, so they are fixed here.
  std::string l1 = "1 28872U 05037B   05333.02012661  .25992681  00000-0  24476-3 0  1534";
  std::string l2 = "2 28872  96.4736 157.9986 0303955 244.0492 110.6523 16.46015938 10708";
  for (std::string* l : {&l1, &l2}) {
    int sum = 0;
    for (int i = 0; i < 68; ++i) sum += std::isdigit(static_cast<unsigned char>((*l)[i])) ? (*l)[i] - '0' : (*l)[i] == '-';
    (*l)[68] = static_cast<char>('0' + sum % 10);
  }
  const auto r = RunMagsim("run " + ShellQuote(kPaperConfig) + " --set epoch=2005-11-29T00:30:00Z --set duration_s=3600" +
                               " --set " + ShellQuote("orbit={type: tle, tle: ['" + l1 + "', '" + l2 + "']}") +
                               " --output " + ShellQuote(out.string()),
                           dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("has decayed (SGP4 error 6)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(OrbitCli, KeplerianCircularWithoutJ2FliesLikeTheCircularOrbit) {
  const magsim_test::TempDir dir;
  const std::string common = " --quiet --set duration_s=600 --set output.log_interval_s=600 --set orbit.inclination_deg=97.4"
                             " --set orbit.sun_synchronous=false --set orbit.raan_deg=20";
  const auto a = RunMagsim("run " + ShellQuote(kPaperConfig) + common + " --set orbit.j2_raan_drift=false --set orbit.arg_latitude_deg=40 --output " +
                               ShellQuote((dir.path() / "a").string()), dir);
  const auto b = RunMagsim("run " + ShellQuote(kPaperConfig) + common +
                               " --set " + ShellQuote("orbit={type: keplerian, altitude_km: 500, j2: false, "
                                                      "inclination_deg: 97.4, raan_deg: 20, true_anomaly_deg: 40}") +
                               " --output " + ShellQuote((dir.path() / "b").string()), dir);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  // Final rows of the igrf loop: the same to the 9 logged digits except the last of a few numbers.
  const std::string la = Read(dir.path() / "a" / "igrf.csv"), lb = Read(dir.path() / "b" / "igrf.csv");
  const std::string ra = la.substr(la.rfind('\n', la.size() - 2) + 1), rb = lb.substr(lb.rfind('\n', lb.size() - 2) + 1);
  std::istringstream sa(ra), sb(rb);
  std::string fa, fb;
  while (std::getline(sa, fa, ',') && std::getline(sb, fb, ',')) {
    const double x = std::stod(fa), y = std::stod(fb);
    EXPECT_NEAR(x, y, 1e-7 * std::max(1.0, std::fabs(x)) + 1e-12) << ra << "\n" << rb;
  }
}

TEST(OrbitCli, TleCatalogCampaignFliesEverySatelliteOfTheFile) {
  // docs/montecarlo.md: a grid of C cells gives run i cell i mod C, so 3 runs fly the 3 entries once.
  const magsim_test::TempDir dir;
  const fs::path out = dir.path() / "mc";
  const auto r = RunMagsim("mc " + ShellQuote(std::string(MAGSIM_SOURCE_DIR) + "/configs/mc_tle.yaml") +
                               " --runs 3 --threads 1 --set duration_s=600 --output " + ShellQuote(out.string()),
                           dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string runs = Read(out / "runs.csv");
  for (const char* name : {"DELTA 1 DEB", "CBERS 2", "SL-12 DEB"}) {
    EXPECT_NE(runs.find(std::string(",") + name + ","), std::string::npos) << name << "\n" << runs;
  }
  const auto bad = RunMagsim("mc " + ShellQuote(std::string(MAGSIM_SOURCE_DIR) + "/configs/mc_tle.yaml") +
                                 " --runs 3 --set " + ShellQuote("orbit.tle_file=no_such.tle") + " --output " +
                                 ShellQuote((dir.path() / "bad").string()),
                             dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir.path() / "bad"));
}

}  // namespace
