// UTC parsing/formatting, decimal years, Julian dates and GMST (docs/conventions.md "Time").
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "core/time.hpp"

namespace magsim {
namespace {

// Decimal years near 2000 are resolved to ulp(2000) = 2.3e-13 yr; a round trip through seconds
// (ulp(1e9 s) = 1.2e-7 s = 3.8e-15 yr) adds little. 1e-12 yr (32 µs) is a few ulps.
constexpr double kTolDecimalYear = 1e-12;

TEST(FieldTime, DecimalYearOfCalendarDates) {
  // Truth: definition (year + elapsed fraction of that calendar year, leap years counted), with the
  // day-of-year counted by hand.
  EXPECT_EQ(DecimalYear(ParseUtcIso8601("2016-01-01T00:00:00Z")), 2016.0);  // exactly
  EXPECT_EQ(DecimalYear(ParseUtcIso8601("2020-01-01")), 2020.0);
  // 2016 is a leap year: Jan 31 + Feb 29 + Mar 31 + Apr 30 + May 31 + Jun 30 = 182 days before 1 July,
  // so 2 July 00:00 is 183 days in.
  EXPECT_NEAR(DecimalYear(ParseUtcIso8601("2016-07-02T00:00:00Z")), 2016.0 + 183.0 / 366.0, kTolDecimalYear);
  EXPECT_NEAR(DecimalYear(ParseUtcIso8601("2016-12-31T00:00:00Z")), 2016.0 + 365.0 / 366.0, kTolDecimalYear);
  EXPECT_NEAR(DecimalYear(ParseUtcIso8601("2015-12-31T00:00:00Z")), 2015.0 + 364.0 / 365.0, kTolDecimalYear);
  EXPECT_NEAR(DecimalYear(ParseUtcIso8601("2015-07-02T12:00:00Z")), 2015.0 + 182.5 / 365.0, kTolDecimalYear);
  // Gregorian century rule: 2000 is a leap year (÷400), 1900 and 2100 are not.
  EXPECT_NEAR(DecimalYear(ParseUtcIso8601("2000-03-01T00:00:00Z")), 2000.0 + 60.0 / 366.0, kTolDecimalYear);
  EXPECT_NEAR(DecimalYear(ParseUtcIso8601("1900-03-01T00:00:00Z")), 1900.0 + 59.0 / 365.0, kTolDecimalYear);
  EXPECT_NEAR(DecimalYear(ParseUtcIso8601("2100-03-01T00:00:00Z")), 2100.0 + 59.0 / 365.0, kTolDecimalYear);
  EXPECT_NO_THROW(ParseUtcIso8601("2000-02-29T00:00:00Z"));
  EXPECT_NO_THROW(ParseUtcIso8601("2024-02-29T23:59:59.999Z"));
  EXPECT_THROW(ParseUtcIso8601("1900-02-29T00:00:00Z"), InputError);
  EXPECT_THROW(ParseUtcIso8601("2023-02-29T00:00:00Z"), InputError);
  // One second before a new year is just below it.
  const double last = DecimalYear(ParseUtcIso8601("2016-12-31T23:59:59Z"));
  EXPECT_LT(last, 2017.0);
  EXPECT_NEAR(last, 2017.0 - 1.0 / (366.0 * 86400.0), kTolDecimalYear);
}

TEST(FieldTime, JulianDate) {
  // Truth: definition of J2000.0 (JD 2451545.0 = 2000-01-01T12:00:00) and Vallado, Fundamentals of
  // Astrodynamics and Applications, Example 3-5: 1992-08-20 12:14 → JD 2448855.009722 (printed to
  // 1e-6 d).
  EXPECT_EQ(JulianDate(ParseUtcIso8601("2000-01-01T12:00:00Z")), 2451545.0);
  EXPECT_EQ(ParseUtcIso8601("2000-01-01T12:00:00Z").seconds_since_j2000, 0.0);
  EXPECT_EQ(JulianDate(ParseUtcIso8601("2000-01-01T00:00:00Z")), 2451544.5);
  EXPECT_NEAR(JulianDate(ParseUtcIso8601("1992-08-20T12:14:00Z")), 2448855.009722, 0.6e-6);
}

TEST(FieldTime, ParsesAcceptedForms) {
  // Truth: definition of the accepted syntax (time.hpp) and the calendar.
  const UtcTime t = UtcFromCalendar(2016, 1, 1, 0, 0, 0.0);
  EXPECT_EQ(ParseUtcIso8601("2016-01-01T00:00:00Z"), t);
  EXPECT_EQ(ParseUtcIso8601("2016-01-01T00:00:00+00:00"), t);
  EXPECT_EQ(ParseUtcIso8601("2016-01-01T00:00:00"), t);
  EXPECT_EQ(ParseUtcIso8601("2016-01-01"), t);
  EXPECT_EQ(ParseUtcIso8601("2016-01-01 00:00:00Z"), t);
  EXPECT_DOUBLE_EQ(ParseUtcIso8601("2016-01-01T00:00:00.25Z").seconds_since_j2000, t.seconds_since_j2000 + 0.25);
  EXPECT_DOUBLE_EQ(ParseUtcIso8601("2016-01-01T13:45:30Z").seconds_since_j2000,
                   t.seconds_since_j2000 + 13 * 3600 + 45 * 60 + 30);
  // 2016-01-01 is 5843.5 days after J2000.0 (16 years, 4 of them leap: 16·365 + 4 = 5844 days from
  // 2000-01-01T00, minus the half day to 12:00).
  EXPECT_EQ(t.seconds_since_j2000, 5843.5 * 86400.0);
}

TEST(FieldTime, RejectsBadStringsWithInputError) {
  // Truth: definition (UTC ISO-8601 only; a valid calendar date and time). Every rejection is an
  // InputError whose message names the input (`what`) and quotes the text.
  const char* bad[] = {
      "2016-13-01T00:00:00Z",      // month 13
      "2016-00-10T00:00:00Z",      // month 0
      "2016-02-30T00:00:00Z",      // 30 February
      "2016-04-31T00:00:00Z",      // 31 April
      "2016-01-00T00:00:00Z",      // day 0
      "2016-01-01T24:00:00Z",      // hour 24
      "2016-01-01T00:60:00Z",      // minute 60
      "2016-01-01T00:00:60Z",      // second 60 (no leap seconds)
      "2016-01-01T00:00:00+02:00", // not UTC
      "2016-01-01T00:00:00-05:00", // not UTC
      "2016-01-01T00:00:00+01",    // not UTC
      "2016-01-01T00:00:00ZZ",     // trailing garbage
      "2016-01-01T00:00:00.Z",     // empty fraction
      "2016-01-01T00:00Z",         // no seconds
      "2016-1-01T00:00:00Z",       // one-digit month
      "16-01-01",                  // two-digit year
      "2016/01/01",                // wrong separators
      "2016-01-01X00:00:00Z",      // wrong date/time separator
      "hello",                     // garbage
      "",                          // empty
      "2016-01-01T-1:00:00Z",      // signed hour
      "2016-01-01T00:-1:00Z",      // signed minute
      "2016-01-01T00:00:-1Z",      // signed second
      "2016-+1-01T00:00:00Z",      // signed month
  };
  for (const char* text : bad) {
    try {
      ParseUtcIso8601(text, "configs/x.yaml:3:8: epoch");
      ADD_FAILURE() << "accepted \"" << text << "\"";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("configs/x.yaml:3:8: epoch"), std::string::npos) << msg;
      EXPECT_NE(msg.find(std::string("\"") + text + "\""), std::string::npos) << msg;
    }
  }
}

TEST(FieldTime, UtcFromDecimalYearIsTheInverse) {
  // Truth: invariant (inverse functions), plus the exact year starts.
  EXPECT_EQ(UtcFromDecimalYear(2016.0), UtcFromCalendar(2016, 1, 1));
  EXPECT_EQ(UtcFromDecimalYear(1900.0), UtcFromCalendar(1900, 1, 1));
  EXPECT_NEAR(UtcFromDecimalYear(2016.5).seconds_since_j2000, UtcFromCalendar(2016, 7, 2).seconds_since_j2000,
              1e-6);  // half of 366 days = 183 days
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> year(1900.0, 2100.0);
  for (int i = 0; i < 10000; ++i) {
    const double y = year(rng);
    EXPECT_NEAR(DecimalYear(UtcFromDecimalYear(y)), y, kTolDecimalYear) << y;
  }
}

TEST(FieldTime, FormatUtcIso8601) {
  // Truth: definition (millisecond resolution, `Z`), hand-written expected strings.
  EXPECT_EQ(FormatUtcIso8601(UtcFromCalendar(2016, 1, 1)), "2016-01-01T00:00:00.000Z");
  EXPECT_EQ(FormatUtcIso8601(UtcTime{0.0}), "2000-01-01T12:00:00.000Z");
  EXPECT_EQ(FormatUtcIso8601(UtcFromCalendar(2024, 2, 29, 23, 59, 59.25)), "2024-02-29T23:59:59.250Z");
  EXPECT_EQ(FormatUtcIso8601(UtcFromCalendar(1900, 3, 1, 6, 7, 8.0)), "1900-03-01T06:07:08.000Z");
  // Rounds to the nearest millisecond, carrying into the next day and year.
  EXPECT_EQ(FormatUtcIso8601(UtcFromCalendar(2016, 12, 31, 23, 59, 59.9996)), "2017-01-01T00:00:00.000Z");
  // Round trip through the parser for random instants (resolution 1 ms).
  std::mt19937 rng(4u);
  std::uniform_real_distribution<double> seconds(-3.2e9, 3.2e9);  // ~1899 … 2101
  for (int i = 0; i < 2000; ++i) {
    const UtcTime t{std::round(seconds(rng) * 1000.0) / 1000.0};
    const std::string text = FormatUtcIso8601(t);
    EXPECT_NEAR(ParseUtcIso8601(text).seconds_since_j2000, t.seconds_since_j2000, 1e-6) << text;
  }
}

TEST(FieldTime, GreenwichMeanSiderealAngleAtPublishedInstants) {
  // Truth: published values of the IAU-1982 GMST.
  //  - Vallado, Fundamentals of Astrodynamics and Applications, Example 3-5:
  //    1992-08-20 12:14 UT1 → GMST = 152.578787886° (printed to 1e-9°).
  //  - Meeus, Astronomical Algorithms, Example 12.a: 1987-04-10 0h UT → 13h10m46.3668s;
  //    Example 12.b: 1987-04-10 19:21:00 UT → 8h34m57.0896s (printed to 1e-4 s = 4.2e-7°).
  // UT1 ≈ UTC: the examples give UT1 (Meeus: UT) and magsim takes the UTC label as UT1, so feeding
  // the published instant as UTC makes the formula see exactly the published argument — the
  // approximation (|UT1 − UTC| < 0.9 s, i.e. < 3.8e-3° of rotation) does not enter this check.
  // Tolerances: evaluated in exact rational arithmetic, the IAU-1982 expression gives
  // 152.5787878517° at Vallado's instant, 3.4e-8° below his printed value (his own rounding), so
  // 1e-7° for Vallado; Meeus prints to 1e-4 s of time = 4.2e-7°, so 5e-7°. Both still resolve every
  // term of the expression (the T² term alone is 2e-6° here).
  const double vallado = GreenwichMeanSiderealAngle(ParseUtcIso8601("1992-08-20T12:14:00Z")) * kRadToDeg;
  EXPECT_NEAR(vallado, 152.578787886, 1e-7);
  const double meeus_a = GreenwichMeanSiderealAngle(ParseUtcIso8601("1987-04-10T00:00:00Z")) * kRadToDeg;
  EXPECT_NEAR(meeus_a, (13.0 + 10.0 / 60.0 + 46.3668 / 3600.0) * 15.0, 5e-7);
  const double meeus_b = GreenwichMeanSiderealAngle(ParseUtcIso8601("1987-04-10T19:21:00Z")) * kRadToDeg;
  EXPECT_NEAR(meeus_b, (8.0 + 34.0 / 60.0 + 57.0896 / 3600.0) * 15.0, 5e-7);
}

TEST(FieldTime, GmstRangeAndRate) {
  // Truth: definition (angle in [0, 2π)) and the sidereal rate: over one solar day GMST advances by
  // 2π (1.00273790935) − 2π ≈ 0.98565° (IAU 1982 rate; the T² term changes it by < 1e-9°/day).
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> seconds(-3.2e9, 3.2e9);
  for (int i = 0; i < 1000; ++i) {
    const UtcTime t{seconds(rng)};
    const double g = GreenwichMeanSiderealAngle(t);
    EXPECT_GE(g, 0.0);
    EXPECT_LT(g, 2.0 * kPi);
  }
  const UtcTime t0 = ParseUtcIso8601("2016-01-01T00:00:00Z");
  const double advance = std::remainder(GreenwichMeanSiderealAngle(t0.PlusSeconds(86400.0)) -
                                            GreenwichMeanSiderealAngle(t0),
                                        2.0 * kPi) *
                         kRadToDeg;
  EXPECT_NEAR(advance, 360.0 * (1.00273790935 - 1.0), 1e-6);
}

}  // namespace
}  // namespace magsim
