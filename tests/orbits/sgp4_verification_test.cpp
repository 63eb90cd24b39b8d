// Truth source: the official SGP4 verification set of Vallado, Crawford, Hujsak & Kelso,
// "Revisiting Spacetrack Report #3", AIAA 2006-6753: the element sets SGP4-VER.TLE and the
// ephemerides tcppver.out that their C++ code (WGS-72, "improved" mode) produced, as Debian's
// python3-sgp4 package ships them in /usr/lib/python3/dist-packages/sgp4/ (scripts/packages.txt
// installs it; the files are read from there, never copied). The error codes of the error cases are
// those the paper's code documents (error 1: mean eccentricity out of range, 6: decayed); the table
// of each error case stops at its last good time, so the next time of the case's own time grid
// must give the error. The deliberate checksum failures of the set are those python3-sgp4's own test
// suite names (tests.py: "33333: Checksum error as expected on both lines", "33334/33335: ... on
// line 1", and its line-2 set {33333, 33335}; 33335's line 2 sums to 7 but carries 1).
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "orbits/sgp4.hpp"
#include "orbits/tle.hpp"
#include "core/input_error.hpp"

namespace magsim {
namespace {

const std::string kDir = "/usr/lib/python3/dist-packages/sgp4/";
// The tolerances: 1 mm and 1 mm/s (the table prints 1e-8 km and 1e-9 km/s).
constexpr double kTolPosition_km = 1e-6;
constexpr double kTolVelocity_km_s = 1e-6;

struct Case {
  std::string line1, line2;
  double start_min, stop_min, step_min;
};

std::vector<Case> ReadCases() {
  std::ifstream in(kDir + "SGP4-VER.TLE");
  // Fail loudly: a missing package must not turn into a silently passing test.
  EXPECT_TRUE(in.good()) << kDir << "SGP4-VER.TLE missing: install python3-sgp4 (scripts/packages.txt)";
  std::vector<Case> cases;
  std::string line, line1;
  while (std::getline(in, line)) {
    if (line.rfind("1 ", 0) == 0) line1 = line;
    if (line.rfind("2 ", 0) != 0) continue;
    Case c{line1.substr(0, 69), line.substr(0, 69), 0, 0, 0};
    std::istringstream extra(line.substr(69));
    extra >> c.start_min >> c.stop_min >> c.step_min;
    cases.push_back(c);
  }
  return cases;
}

struct Row {
  double t_min;
  Eigen::Vector3d r_km, v_km_s;
};

// tcppver.out: a "<number> xx" header per case, then rows t x y z vx vy vz [elements, date].
std::vector<std::pair<int, std::vector<Row>>> ReadEphemerides() {
  std::ifstream in(kDir + "tcppver.out");
  EXPECT_TRUE(in.good()) << kDir << "tcppver.out missing: install python3-sgp4 (scripts/packages.txt)";
  std::vector<std::pair<int, std::vector<Row>>> out;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    if (line.find("xx") != std::string::npos) {
      int number = 0;
      s >> number;
      out.emplace_back(number, std::vector<Row>{});
      continue;
    }
    Row r;
    if (!(s >> r.t_min >> r.r_km.x() >> r.r_km.y() >> r.r_km.z() >> r.v_km_s.x() >> r.v_km_s.y() >> r.v_km_s.z())) continue;
    out.back().second.push_back(r);
  }
  return out;
}

TEST(dynamics_sgp4, VerificationSetNearEarthCases) {
  const std::vector<Case> cases = ReadCases();
  const auto tables = ReadEphemerides();
  ASSERT_EQ(cases.size(), 33u);
  ASSERT_EQ(tables.size(), cases.size());
  // Error cases among the near-Earth sets, by catalogue number: {code, first time of the error [min]}.
  const std::map<int, std::pair<Sgp4Error, double>> expected_errors = {
      {22312, {Sgp4Error::kMeanEccentricity, 494.2028672}},
      {28350, {Sgp4Error::kMeanEccentricity, 1560.0}},
      {28872, {Sgp4Error::kDecayed, 55.0}},
      {29141, {Sgp4Error::kDecayed, 440.0}},
  };
  int near_earth = 0, deep_space = 0, rows = 0, errors_seen = 0;
  double worst_r_km = 0.0, worst_v_km_s = 0.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const TwoLineElements tle = ParseTle(cases[i].line1, cases[i].line2, "line1", "line2", TleChecksum::kSkip);
    ASSERT_EQ(tle.catalog_number, tables[i].first);
    std::unique_ptr<Sgp4> sgp4;
    try {
      sgp4 = std::make_unique<Sgp4>(tle, "case");
    } catch (const InputError& e) {
      // Only deep-space sets may be refused, and with the SDP4 message.
      EXPECT_NE(std::string(e.what()).find("deep-space"), std::string::npos) << tle.catalog_number << ": " << e.what();
      ++deep_space;
      continue;
    }
    ++near_earth;
    const std::vector<Row>& table = tables[i].second;
    ASSERT_FALSE(table.empty());
    for (const Row& row : table) {
      const Sgp4State s = sgp4->Propagate(row.t_min);
      ASSERT_EQ(s.error, Sgp4Error::kNone) << tle.catalog_number << " at " << row.t_min;
      const double dr = (s.r_TEME_km - row.r_km).norm(), dv = (s.v_TEME_km_s - row.v_km_s).norm();
      EXPECT_LE(dr, kTolPosition_km) << tle.catalog_number << " at " << row.t_min << " min";
      EXPECT_LE(dv, kTolVelocity_km_s) << tle.catalog_number << " at " << row.t_min << " min";
      worst_r_km = std::max(worst_r_km, dr);
      worst_v_km_s = std::max(worst_v_km_s, dv);
      ++rows;
    }
    const auto expected = expected_errors.find(tle.catalog_number);
    if (expected != expected_errors.end()) {
      const double next_min = table.back().t_min + cases[i].step_min;
      EXPECT_NEAR(next_min, expected->second.second, 1e-6) << tle.catalog_number;
      EXPECT_EQ(sgp4->Propagate(next_min).error, expected->second.first) << tle.catalog_number;
      ++errors_seen;
    } else {
      // A case without an error covers its whole time grid.
      EXPECT_NEAR(table.back().t_min, cases[i].stop_min, 1e-6) << tle.catalog_number;
    }
  }
  EXPECT_EQ(near_earth, 9);
  EXPECT_EQ(deep_space, 24);
  EXPECT_EQ(errors_seen, 4);
  std::printf("SGP4 verification: %d near-Earth cases, %d rows; max |dr| = %.3g mm, max |dv| = %.3g mm/s\n",
              near_earth, rows, worst_r_km * 1e6, worst_v_km_s * 1e6);
}

TEST(dynamics_sgp4, VerificationSetChecksumsFailWhereTheSetSaysSo) {
  std::set<int> bad_line1, bad_line2;
  for (const Case& c : ReadCases()) {
    const int number = std::stoi(c.line1.substr(2, 5));
    try {
      ParseTle(c.line1, c.line2, "l1", "l2");
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.rfind("l1:", 0) == 0) bad_line1.insert(number);
      else bad_line2.insert(number);
      EXPECT_NE(what.find("checksum"), std::string::npos) << what;
    }
    // Line 2 alone (line 1 re-summed so that only line 2's checksum is judged).
    std::string l1 = c.line1;
    int sum = 0;
    for (int k = 0; k < 68; ++k) sum += std::isdigit(static_cast<unsigned char>(l1[k])) ? l1[k] - '0' : l1[k] == '-';
    l1[68] = static_cast<char>('0' + sum % 10);
    try {
      ParseTle(l1, c.line2, "l1", "l2");
    } catch (const InputError&) {
      bad_line2.insert(number);
    }
  }
  EXPECT_EQ(bad_line1, (std::set<int>{33333, 33334, 33335}));
  EXPECT_EQ(bad_line2, (std::set<int>{33333, 33335}));
}

}  // namespace
}  // namespace magsim
