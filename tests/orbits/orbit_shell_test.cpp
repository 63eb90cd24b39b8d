// Unphysical SGP4 solutions stop at the orbit shell (orbits/orbit_propagator.hpp): a state whose
// altitude |r| − 6378.137 km leaves (100, 40 000) km is never returned; the propagator throws an
// InputError naming the satellite and the time instead. Truth: the times and altitudes below were
// computed with python3-sgp4 (Debian's `sgp4` module, Vallado's own C++ SGP4 wrapped for Python,
// an implementation independent of dynamics/sgp4.cpp) for the same element sets, sampling every 60 s
// from the TLE epoch; and the invariant that every state returned lies inside the shell.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "orbits/orbit_propagator.hpp"
#include "orbits/sgp4.hpp"
#include "orbits/tle.hpp"
#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "tests/synthetic_tle.hpp"

namespace magsim {
namespace {

// CBERS 2 of the verification set with B* = 9.16 /Earth radii (" 91600+1"): drag so large that SGP4's
// secular semi-major axis factor (1 − C1 t − …)² passes zero and then grows without bound, and SGP4
// reports no error code (python3-sgp4: altitude 99.30 km at 113 400 s, 3.4e9 km at 20 days, error 0).
TwoLineElements RunawayTle() {
  const std::string entry = magsim_test::SyntheticTleEntry(0, " 91600+1");
  const std::size_t l1 = entry.find('\n') + 1, l2 = entry.find('\n', l1) + 1;
  return ParseTle(entry.substr(l1, 69), entry.substr(l2, 69), "runaway:2", "runaway:3");
}

double AltitudeKm(const Eigen::Vector3d& r_I_m) { return (r_I_m.norm() - kOrbitReferenceRadius_m) / 1e3; }

// The first 60 s sample at which At() throws, or −1 within `limit_s`.
double FirstRefusal_s(OrbitPropagator& orbit, double limit_s, std::string* message) {
  for (double t = 0.0; t <= limit_s; t += 60.0) {
    try {
      const OrbitState s = orbit.At(t);
      const double h = AltitudeKm(s.r_I_m);
      EXPECT_TRUE(h > 100.0 && h < 40000.0) << "a state outside the shell was returned at t = " << t << " s: " << h;
    } catch (const InputError& e) {
      *message = e.what();
      return t;
    }
  }
  return -1.0;
}

TEST(orbits_orbit_shell, ARunawayDragSolutionIsRefusedWhereItFallsBelowTheFloor) {
  const TwoLineElements tle = RunawayTle();
  auto orbit = MakeSgp4Propagator(tle, tle.epoch, "runaway.tle:1 (\"SAT 000000\", catalog number 1)");
  std::string message;
  // python3-sgp4: 100.19 km at 113 340 s, 99.30 km at 113 400 s (the first sample below 100 km).
  EXPECT_EQ(FirstRefusal_s(*orbit, 2.0 * 86400.0, &message), 113400.0);
  EXPECT_NE(message.find("runaway.tle:1 (\"SAT 000000\", catalog number 1): at t = 113400 s into the run"),
            std::string::npos) << message;
  EXPECT_NE(message.find("below the 100 km floor of the orbit shell (the satellite decays)"), std::string::npos) << message;
  // The UTC time of the refusal: the epoch 2006-06-26T18:52:04.080 (day 177.78615833) + 113 400 s.
  EXPECT_NE(message.find("(2006-06-28T02:22:04.080Z, 1890 min after the TLE epoch)"), std::string::npos) << message;
}

TEST(orbits_orbit_shell, ASolutionFlungBeyondTheCeilingIsRefusedAtOnce) {
  const TwoLineElements tle = RunawayTle();
  // 20 days after the epoch python3-sgp4 puts it 3.41e9 km up, with SGP4 error 0.
  auto orbit = MakeSgp4Propagator(tle, tle.epoch.PlusSeconds(20.0 * 86400.0), "runaway");
  try {
    orbit->At(0.0);
    FAIL() << "a state 3e9 km up was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beyond the 40000 km ceiling of the orbit shell"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("28800 min after the TLE epoch"), std::string::npos) << e.what();
  }
  // The raw SGP4 state (no shell) is indeed that far out: the refusal is not a formula fault.
  const Sgp4 sgp4(tle, "runaway");
  EXPECT_GT(sgp4.Propagate(20.0 * 1440.0).r_TEME_km.norm(), 1e9);
  EXPECT_EQ(sgp4.Propagate(20.0 * 1440.0).error, Sgp4Error::kNone);
}

TEST(orbits_orbit_shell, NoStateOutsideTheShellIsEverReturned) {
  // Three sets: the near-Earth CBERS 2 as issued (inside all the time), its B* = 0.916 twin (python3-
  // sgp4: first below 100 km at 1 119 060 s, 12.95 days) and the runaway twin above.
  for (const std::string& bstar : {std::string(" 35940-4"), std::string(" 91600-0"), std::string(" 91600+1")}) {
    const std::string entry = magsim_test::SyntheticTleEntry(7, bstar);
    const std::size_t l1 = entry.find('\n') + 1, l2 = entry.find('\n', l1) + 1;
    const TwoLineElements tle = ParseTle(entry.substr(l1, 69), entry.substr(l2, 69), "a", "b");
    auto orbit = MakeSgp4Propagator(tle, tle.epoch, "t");
    std::string message;
    const double refused = FirstRefusal_s(*orbit, 14.0 * 86400.0, &message);
    const double expected = bstar == " 35940-4" ? -1.0 : bstar == " 91600-0" ? 1119060.0 : 113400.0;
    EXPECT_EQ(refused, expected) << bstar << ": " << message;
  }
}

TEST(orbits_orbit_shell, TheShellRuleNamesTheAltitude) {
  // Closed forms: points on the x axis at the reference radius plus the altitude.
  const auto at = [](double altitude_km) { return Eigen::Vector3d(kOrbitReferenceRadius_m + altitude_km * 1e3, 0, 0); };
  EXPECT_EQ(OrbitShellViolation(at(500.0)), "");
  EXPECT_EQ(OrbitShellViolation(at(100.001)), "");
  EXPECT_EQ(OrbitShellViolation(at(39999.9)), "");
  EXPECT_NE(OrbitShellViolation(at(100.0)).find("altitude 100 km: below the 100 km floor"), std::string::npos);
  EXPECT_NE(OrbitShellViolation(at(-6000.0)).find("below the 100 km floor"), std::string::npos);
  EXPECT_NE(OrbitShellViolation(at(40000.0)).find("beyond the 40000 km ceiling"), std::string::npos);
  EXPECT_NE(OrbitShellViolation(Eigen::Vector3d(1e300, 1e300, 0)).find("beyond"), std::string::npos);
  const double nan = std::nan("");
  EXPECT_NE(OrbitShellViolation(Eigen::Vector3d(nan, 0, 0)).find("below"), std::string::npos);  // never inside
}

TEST(orbits_orbit_shell, DeepSpaceSetsAreRefusedNamingSdp4) {
  // Mean motion 2 rev/day: a 720 min period, SDP4's domain (≥ 225 min).
  std::string entry = magsim_test::SyntheticTleEntry(3);
  const std::size_t l1 = entry.find('\n') + 1, l2 = entry.find('\n', l1) + 1;
  std::string line2 = entry.substr(l2, 69);
  line2.replace(52, 11, " 2.00000000");
  line2 = magsim_test::WithChecksum(line2);
  try {
    MakeSgp4Propagator(ParseTle(entry.substr(l1, 69), line2, "a", "b"), UtcTime{}, "deep.tle:1");
    FAIL();
  } catch (const InputError& e) {
    // 2π / n with the Brouwer mean motion, a little under the 720 min of the Kozai 2 rev/day.
    EXPECT_NE(std::string(e.what()).find("deep.tle:1: period 719.9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("needs SDP4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace magsim
