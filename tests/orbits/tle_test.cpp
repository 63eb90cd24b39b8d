// Truth sources: the TLE column layout and checksum rule of Spacetrack Report No. 3 / Vallado et al.
// (2006) Appendix A; the element values of the verification set's first case (catalogue 00005, as
// printed in SGP4-VER.TLE: i = 34.2682°, Ω = 348.7242°, e = 0.1859667, ω = 331.7664°, M = 19.3264°,
// n = 10.82419157 rev/day, B* = 0.28098e-4, epoch 2000 day 179.78495062); every malformed-line case
// (wrong length, bad checksum, non-numeric field, eccentricity form, decayed orbit),
// each asserting that the message names the line and the rule.
#include "orbits/tle.hpp"

#include <gtest/gtest.h>

#include "orbits/orbit_propagator.hpp"
#include "orbits/sgp4.hpp"
#include "core/input_error.hpp"

namespace magsim {
namespace {

const std::string kLine1 = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
const std::string kLine2 = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";

// Recomputes column 69 so that a test can break one field without also breaking the checksum.
std::string WithChecksum(std::string line) {
  int sum = 0;
  for (int i = 0; i < 68; ++i) sum += std::isdigit(static_cast<unsigned char>(line[i])) ? line[i] - '0' : line[i] == '-';
  line[68] = static_cast<char>('0' + sum % 10);
  return line;
}

std::string Replace(std::string line, int first_column, const std::string& text) {
  line.replace(static_cast<std::size_t>(first_column - 1), text.size(), text);
  return WithChecksum(line);
}

std::string ErrorOf(const std::string& l1, const std::string& l2) {
  try {
    ParseTle(l1, l2, "f.tle:2", "f.tle:3");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(dynamics_tle, ParsesTheVerificationSetsFirstCase) {
  const TwoLineElements t = ParseTle(kLine1, kLine2, "a", "b");
  EXPECT_EQ(t.catalog_number, 5);
  EXPECT_DOUBLE_EQ(t.inclination_deg, 34.2682);
  EXPECT_DOUBLE_EQ(t.raan_deg, 348.7242);
  EXPECT_DOUBLE_EQ(t.eccentricity, 0.1859667);
  EXPECT_DOUBLE_EQ(t.arg_perigee_deg, 331.7664);
  EXPECT_DOUBLE_EQ(t.mean_anomaly_deg, 19.3264);
  EXPECT_DOUBLE_EQ(t.mean_motion_rev_day, 10.82419157);
  EXPECT_NEAR(t.bstar_per_earth_radius, 0.28098e-4, 1e-18);
  EXPECT_DOUBLE_EQ(t.mean_motion_dot_rev_day2, 0.00000023);
  // 2000 day 179.78495062 = 2000-06-27 18:50:19.733568 UTC.
  EXPECT_NEAR(t.epoch.seconds_since_j2000, UtcFromCalendar(2000, 6, 27, 18, 50, 19.733568).seconds_since_j2000, 1e-4);
}

TEST(dynamics_tle, TrailingCarriageReturnAndBlanksAreAccepted) {
  EXPECT_NO_THROW(ParseTle(kLine1 + "\r", kLine2 + "  ", "a", "b"));
}

TEST(dynamics_tle, EveryMalformedLineNamesTheLineAndTheRule) {
  EXPECT_EQ(ErrorOf(kLine1.substr(0, 68), kLine2), "f.tle:2: TLE line 1 has 68 characters: must have exactly 69");
  EXPECT_EQ(ErrorOf(kLine1, kLine2 + "9"), "f.tle:3: TLE line 2 has 70 characters: must have exactly 69");
  std::string bad = kLine1;
  bad[68] = '0';
  EXPECT_EQ(ErrorOf(bad, kLine2),
            "f.tle:2: TLE line 1 checksum (column 69) = \"0\": must be 3 (sum of digits, '-' = 1, modulo 10)");
  EXPECT_EQ(ErrorOf(kLine2, kLine1), "f.tle:2: TLE line 1 must start with \"1 \"");
  EXPECT_EQ(ErrorOf(kLine1, Replace(kLine2, 9, " 34.2x82")),
            "f.tle:3: inclination (columns 9-16) = \" 34.2x82\": not a number");
  EXPECT_EQ(ErrorOf(kLine1, Replace(kLine2, 53, "10.8241915x")),
            "f.tle:3: mean motion (columns 53-63) = \"10.8241915x\": not a number");
  EXPECT_EQ(ErrorOf(Replace(kLine1, 21, "179.7849506a"), kLine2),
            "f.tle:2: epoch day (columns 21-32) = \"179.7849506a\": not a number");
  EXPECT_NE(ErrorOf(Replace(kLine1, 54, " 28O98-4"), kLine2).find("f.tle:2: B* (columns 54-61)"), std::string::npos);
  EXPECT_EQ(ErrorOf(kLine1, Replace(kLine2, 27, "-859667")),
            "f.tle:3: eccentricity (columns 27-33) = \"-859667\": must be 7 digits with an implied leading \"0.\" "
            "(so 0 <= e < 1)");
  EXPECT_EQ(ErrorOf(kLine1, Replace(kLine2, 27, "1.00000")),
            "f.tle:3: eccentricity (columns 27-33) = \"1.00000\": must be 7 digits with an implied leading \"0.\" "
            "(so 0 <= e < 1)");
  EXPECT_EQ(ErrorOf(kLine1, Replace(kLine2, 9, "194.2682")), "f.tle:3: inclination [deg] = 194.268: must be in [0, 180]");
  EXPECT_EQ(ErrorOf(kLine1, Replace(kLine2, 3, "00006")), "f.tle:3: catalog number 6 differs from line 1's 5");
  EXPECT_EQ(ErrorOf(Replace(kLine1, 21, "400.00000000"), kLine2), "f.tle:2: epoch day = 400: must be in [1, 367)");
}

TEST(dynamics_tle, CatalogFindsEntriesByNameAndNamesBadLines) {
  const std::string text = "SAT A\n" + kLine1 + "\n" + kLine2 + "\n\nSAT B\r\n" + kLine1 + "\r\n" + kLine2 + "\r\n";
  const auto catalog = ParseTleCatalog(text, "c.tle");
  ASSERT_EQ(catalog.size(), 2u);
  EXPECT_EQ(FindTle(catalog, "SAT B", "orbit.tle_name").name, "SAT B");
  EXPECT_THROW(FindTle(catalog, "SAT C", "orbit.tle_name"), InputError);
  try {
    ParseTleCatalog("SAT A\n" + kLine1 + "\n" + kLine2.substr(0, 60) + "\n", "c.tle");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "c.tle:3: TLE line 2 has 60 characters: must have exactly 69");
  }
  try {
    ParseTleCatalog("SAT A\n" + kLine1 + "\n", "c.tle");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "c.tle:2: TLE line 1 without a line 2");
  }
  EXPECT_THROW(ParseTleCatalog("\n\n", "c.tle"), InputError);
}

TEST(dynamics_tle, DeepSpaceAndDecayedSetsAreRefused) {
  // Molniya-like period (2 rev/day = 720 min): SDP4 territory.
  const std::string deep2 = Replace(kLine2, 53, " 2.00000000");
  try {
    Sgp4(ParseTle(kLine1, deep2, "a", "b"), "orbit.tle");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("orbit.tle: period 720"), std::string::npos) << e.what();
  }
  // The verification set's MINOTAUR R/B (28872, perigee −51 km) decays 55 min after its epoch: a run
  // that starts an hour later is refused with the time and SGP4's error 6.
  const std::string l1 = "1 28872U 05037B   05333.02012661  .25992681  00000-0  24476-3 0  1534";
  const std::string l2 = "2 28872  96.4736 157.9986 0303955 244.0492 110.6523 16.46015938 10708";
  const TwoLineElements tle = ParseTle(l1, l2, "a", "b", TleChecksum::kSkip);
  auto orbit = MakeSgp4Propagator(tle, tle.epoch.PlusSeconds(3600.0), "orbit.tle");
  try {
    orbit->At(0.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has decayed (SGP4 error 6)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace magsim
