#include "time.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/constants.hpp"
#include "core/input_error.hpp"

namespace magsim {
namespace {

constexpr double kSecondsPerDay = 86400.0;
// Days from 1970-01-01 to 2000-01-01, plus half a day to reach J2000.0 (12:00).
constexpr double kUnixSecondsAtJ2000 = 10957.0 * kSecondsPerDay + 43200.0;

bool IsLeapYear(std::int64_t y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int DaysInMonth(std::int64_t y, int month) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && IsLeapYear(y) ? 29 : kDays[month - 1];
}

// Days since 1970-01-01 of a proleptic Gregorian date (era arithmetic over 400-year cycles).
std::int64_t DaysFromCivil(std::int64_t y, int month, int day) {
  y -= month <= 2 ? 1 : 0;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t year_of_era = y - era * 400;
  const int shifted_month = month > 2 ? month - 3 : month + 9;  // March = 0
  const std::int64_t day_of_year = (153 * shifted_month + 2) / 5 + day - 1;
  const std::int64_t day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + day_of_era - 719468;
}

struct Civil {
  std::int64_t year;
  int month;
  int day;
};

Civil CivilFromDays(std::int64_t days) {
  days += 719468;
  const std::int64_t era = (days >= 0 ? days : days - 146096) / 146097;
  const std::int64_t day_of_era = days - era * 146097;
  const std::int64_t year_of_era =
      (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
  const std::int64_t day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
  const std::int64_t mp = (5 * day_of_year + 2) / 153;
  const int day = static_cast<int>(day_of_year - (153 * mp + 2) / 5 + 1);
  const int month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  return {year_of_era + era * 400 + (month <= 2 ? 1 : 0), month, day};
}

double UnixSeconds(UtcTime t) { return t.seconds_since_j2000 + kUnixSecondsAtJ2000; }

[[noreturn]] void BadTime(std::string_view text, const std::string& what, const char* rule) {
  throw InputError(what + " = " + QuoteForMessage(text) + ": " + rule);
}

// Reads exactly `width` decimal digits at `pos` (no sign: from_chars alone would accept "-1").
bool ReadDigits(std::string_view s, std::size_t pos, std::size_t width, int& out) {
  if (pos + width > s.size()) return false;
  for (std::size_t i = pos; i < pos + width; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
  }
  const auto* first = s.data() + pos;
  const auto [ptr, ec] = std::from_chars(first, first + width, out);
  return ec == std::errc() && ptr == first + width;
}

}  // namespace

UtcTime UtcFromCalendar(int year, int month, int day, int hour, int minute, double second) {
  const double days = static_cast<double>(DaysFromCivil(year, month, day));
  const double unix_s = days * kSecondsPerDay + hour * 3600.0 + minute * 60.0 + second;
  return UtcTime{unix_s - kUnixSecondsAtJ2000};
}

UtcTime ParseUtcIso8601(std::string_view text, const std::string& what) {
  constexpr const char* kRule = "expected a UTC ISO-8601 time such as 2016-01-01T00:00:00Z";
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, whole_second = 0;
  if (!ReadDigits(text, 0, 4, year) || text.size() < 10 || text[4] != '-' || text[7] != '-' ||
      !ReadDigits(text, 5, 2, month) || !ReadDigits(text, 8, 2, day)) {
    BadTime(text, what, kRule);
  }
  double second = 0.0;
  std::size_t pos = 10;
  if (pos < text.size()) {
    if ((text[pos] != 'T' && text[pos] != ' ') || !ReadDigits(text, pos + 1, 2, hour) ||
        pos + 3 >= text.size() || text[pos + 3] != ':' || !ReadDigits(text, pos + 4, 2, minute) ||
        pos + 6 >= text.size() || text[pos + 6] != ':' || !ReadDigits(text, pos + 7, 2, whole_second)) {
      BadTime(text, what, kRule);
    }
    pos += 9;
    second = whole_second;
    if (pos < text.size() && text[pos] == '.') {
      const std::size_t start = pos;
      ++pos;
      while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9') ++pos;
      if (pos == start + 1) BadTime(text, what, kRule);
      double fraction = 0.0;
      std::from_chars(text.data() + start, text.data() + pos, fraction);
      second += fraction;
    }
    const std::string_view zone = text.substr(pos);
    if (zone != "Z" && zone != "+00:00" && zone != "") {
      BadTime(text, what, "only UTC times are accepted (suffix Z or +00:00)");
    }
  }
  if (month < 1 || month > 12 || day < 1 || day > DaysInMonth(year, month) || hour > 23 || minute > 59 ||
      second >= 60.0) {
    BadTime(text, what, "not a valid calendar date and time");
  }
  return UtcFromCalendar(year, month, day, hour, minute, second);
}

std::string FormatUtcIso8601(UtcTime t) {
  const double unix_s = UnixSeconds(t);
  const double rounded_ms = std::round(unix_s * 1000.0);
  const auto total_ms = static_cast<std::int64_t>(rounded_ms);
  std::int64_t days = total_ms / 86400000;
  std::int64_t ms_of_day = total_ms % 86400000;
  if (ms_of_day < 0) {
    ms_of_day += 86400000;
    --days;
  }
  const Civil c = CivilFromDays(days);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%04lld-%02d-%02dT%02d:%02d:%02d.%03dZ", static_cast<long long>(c.year), c.month,
                c.day, static_cast<int>(ms_of_day / 3600000), static_cast<int>(ms_of_day / 60000 % 60),
                static_cast<int>(ms_of_day / 1000 % 60), static_cast<int>(ms_of_day % 1000));
  return buf;
}

double DecimalYear(UtcTime t) {
  const double unix_s = UnixSeconds(t);
  const auto days = static_cast<std::int64_t>(std::floor(unix_s / kSecondsPerDay));
  const std::int64_t year = CivilFromDays(days).year;
  const double start = static_cast<double>(DaysFromCivil(year, 1, 1)) * kSecondsPerDay;
  const double length = (IsLeapYear(year) ? 366.0 : 365.0) * kSecondsPerDay;
  return static_cast<double>(year) + (unix_s - start) / length;
}

UtcTime UtcFromDecimalYear(double decimal_year) {
  const auto year = static_cast<std::int64_t>(std::floor(decimal_year));
  const double start = static_cast<double>(DaysFromCivil(year, 1, 1)) * kSecondsPerDay;
  const double length = (IsLeapYear(year) ? 366.0 : 365.0) * kSecondsPerDay;
  return UtcTime{start + (decimal_year - static_cast<double>(year)) * length - kUnixSecondsAtJ2000};
}

double JulianDate(UtcTime t) { return 2451545.0 + t.seconds_since_j2000 / kSecondsPerDay; }

double GreenwichMeanSiderealAngle(UtcTime t) {
  // IAU-1982 GMST in seconds of time (Aoki et al. 1982), T in Julian centuries of UT1 from J2000.0.
  const double centuries = t.seconds_since_j2000 / (kSecondsPerDay * 36525.0);
  const double gmst_s = 67310.54841 + (876600.0 * 3600.0 + 8640184.812866) * centuries +
                        0.093104 * centuries * centuries - 6.2e-6 * centuries * centuries * centuries;
  double reduced = std::fmod(gmst_s, kSecondsPerDay);
  if (reduced < 0.0) reduced += kSecondsPerDay;
  return reduced * (2.0 * kPi / kSecondsPerDay);
}

}  // namespace magsim
