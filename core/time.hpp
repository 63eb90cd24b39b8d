#pragma once
/// UTC instants, decimal years and Greenwich mean sidereal time (docs/conventions.md "Time").
///
/// UT1 is taken equal to UTC (|UT1 − UTC| < 0.9 s, i.e. < 4e-3° of Earth rotation), an accepted
/// approximation for field-model studies. Leap seconds are not modelled: a UTC instant is a count of
/// SI seconds on the proleptic Gregorian calendar with 86 400 s days.
#include <cstdint>
#include <string>
#include <string_view>

namespace magsim {

/// A UTC instant, stored as seconds since 2000-01-01T12:00:00Z (J2000.0 as a UTC epoch).
struct UtcTime {
  double seconds_since_j2000{0.0};  ///< [s]

  UtcTime PlusSeconds(double dt_s) const { return UtcTime{seconds_since_j2000 + dt_s}; }
  bool operator==(const UtcTime&) const = default;
};

/// Parses `YYYY-MM-DDTHH:MM:SS[.fff][Z|+00:00]` (also a plain date `YYYY-MM-DD`).
/// Throws InputError naming `what` (e.g. "configs/a.yaml:3:8: epoch") on anything else.
UtcTime ParseUtcIso8601(std::string_view text, const std::string& what = "time");

/// ISO-8601 text with millisecond resolution and a `Z` suffix.
std::string FormatUtcIso8601(UtcTime t);

UtcTime UtcFromCalendar(int year, int month, int day, int hour = 0, int minute = 0, double second = 0.0);

/// Year plus the elapsed fraction of that calendar year (leap years counted), as IGRF/WMM expect.
double DecimalYear(UtcTime t);

/// Inverse of DecimalYear.
UtcTime UtcFromDecimalYear(double decimal_year);

/// Julian date (UTC ≈ UT1).
double JulianDate(UtcTime t);

/// Greenwich mean sidereal angle [rad] in [0, 2π), IAU-1982 expression with UT1 ≈ UTC.
double GreenwichMeanSiderealAngle(UtcTime t);

}  // namespace magsim
