#include "tle.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <mutex>
#include <sstream>

#include "core/input_error.hpp"
#include "core/input_file.hpp"

namespace magsim {
namespace {

constexpr std::size_t kTleLineLength = 69;

[[noreturn]] void Fail(const std::string& where, const std::string& rule) { throw InputError(where + ": " + rule); }

std::string_view TrimRight(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t' || s.back() == '\n')) {
    s.remove_suffix(1);
  }
  return s;
}

std::string_view Trim(std::string_view s) {
  s = TrimRight(s);
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  return s;
}

/// Columns first..last (1-based, inclusive, as the format documents them).
std::string_view Columns(std::string_view line, int first, int last) {
  return line.substr(static_cast<std::size_t>(first - 1), static_cast<std::size_t>(last - first + 1));
}

// Built by appending: GCC 12 warns falsely (-Wrestrict) on "\"" + std::string(s) once inlined.
std::string Quoted(std::string_view s) {
  std::string quoted;
  quoted.reserve(s.size() + 2);
  quoted.append(1, '"').append(s).append(1, '"');
  return quoted;
}

std::string ColumnText(int first, int last) {
  return "columns " + std::to_string(first) + "-" + std::to_string(last);
}

/// A plain decimal number (optional sign, digits, optional point) in the columns; blanks around it.
double Decimal(std::string_view line, int first, int last, const char* field, const std::string& where) {
  const std::string_view raw = Columns(line, first, last);
  std::string_view s = Trim(raw);
  std::string text(s);
  // A leading "+" or a bare ".5" are valid in TLEs; from_chars wants neither sign nor missing digit.
  bool negative = false;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
    negative = text[0] == '-';
    text.erase(0, 1);
  }
  bool digit_seen = false, ok = !text.empty();
  int points = 0;
  for (char c : text) {
    if (std::isdigit(static_cast<unsigned char>(c))) digit_seen = true;
    else if (c == '.') ++points;
    else ok = false;
  }
  ok = ok && digit_seen && points <= 1;
  double value = 0.0;
  if (ok) {
    // A leading '.' gets a '0' (appended, not inserted: GCC 12 warns falsely on insert(0, …)).
    const std::string digits = text[0] == '.' ? std::string(1, '0').append(text) : text;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    ok = ec == std::errc() && end == digits.data() + digits.size() && std::isfinite(value);
  }
  if (!ok) Fail(where, std::string(field) + " (" + ColumnText(first, last) + ") = " + Quoted(raw) + ": not a number");
  return negative ? -value : value;
}

/// The "implied decimal point" form: [sign]ddddd±d = ±0.ddddd × 10^(±d) (n-ddot and B*).
double ImpliedDecimal(std::string_view line, int first, int last, const char* field, const std::string& where) {
  const std::string_view raw = Columns(line, first, last);
  std::string_view s = Trim(raw);
  auto bad = [&]() {
    Fail(where, std::string(field) + " (" + ColumnText(first, last) + ") = " + Quoted(raw) +
                    ": expected [sign]ddddd±d (implied decimal point, e.g. 12345-4 = 0.12345e-4)");
  };
  double sign = 1.0;
  if (!s.empty() && (s.front() == '-' || s.front() == '+')) {
    sign = s.front() == '-' ? -1.0 : 1.0;
    s.remove_prefix(1);
  }
  if (s.size() < 3 || s.size() > 7) bad();
  const char exponent_sign = s[s.size() - 2], exponent_digit = s[s.size() - 1];
  if ((exponent_sign != '-' && exponent_sign != '+') || !std::isdigit(static_cast<unsigned char>(exponent_digit))) bad();
  const std::string_view mantissa = s.substr(0, s.size() - 2);
  double m = 0.0, scale = 0.1;
  for (char c : mantissa) {
    if (!std::isdigit(static_cast<unsigned char>(c))) bad();
    m += (c - '0') * scale;
    scale *= 0.1;
  }
  const int exponent = (exponent_sign == '-' ? -1 : 1) * (exponent_digit - '0');
  return sign * m * std::pow(10.0, exponent);
}

/// Digits with optional leading blanks (catalogue numbers, counters); blank fields read as 0.
long Integer(std::string_view line, int first, int last, const char* field, const std::string& where, bool allow_blank) {
  const std::string_view raw = Columns(line, first, last);
  const std::string_view s = Trim(raw);
  long value = 0;
  bool ok = !s.empty() || allow_blank;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) ok = false;
    else value = 10 * value + (c - '0');  // at most 5 digits: no overflow
  }
  if (!ok) Fail(where, std::string(field) + " (" + ColumnText(first, last) + ") = " + Quoted(raw) + ": expected digits");
  return value;
}

void CheckRange(double value, double low, double high, bool high_open, const char* field, const std::string& where) {
  const bool ok = value >= low && (high_open ? value < high : value <= high);
  if (!ok) {
    std::ostringstream os;
    os << field << " = " << value << ": must be in [" << low << ", " << high << (high_open ? ")" : "]");
    Fail(where, os.str());
  }
}

/// Length, line number and checksum; returns the line without its trailing CR/blanks.
std::string_view CheckedLine(std::string_view line, char number, const std::string& where, TleChecksum checksum) {
  line = TrimRight(line);
  if (line.size() != kTleLineLength) {
    Fail(where, "TLE line " + std::string(1, number) + " has " + std::to_string(line.size()) +
                    " characters: must have exactly 69");
  }
  if (line[0] != number || line[1] != ' ') {
    Fail(where, "TLE line " + std::string(1, number) + " must start with \"" + std::string(1, number) + " \"");
  }
  for (char c : line) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) {
      Fail(where, "TLE line " + std::string(1, number) + " holds a control or non-ASCII character");
    }
  }
  if (checksum == TleChecksum::kVerify) {
    int sum = 0;
    for (std::size_t i = 0; i + 1 < kTleLineLength; ++i) {
      if (std::isdigit(static_cast<unsigned char>(line[i]))) sum += line[i] - '0';
      else if (line[i] == '-') sum += 1;
    }
    const char given = line[kTleLineLength - 1];
    if (!std::isdigit(static_cast<unsigned char>(given)) || given - '0' != sum % 10) {
      Fail(where, "TLE line " + std::string(1, number) + " checksum (column 69) = " + Quoted(std::string(1, given)) +
                      ": must be " + std::to_string(sum % 10) + " (sum of digits, '-' = 1, modulo 10)");
    }
  }
  return line;
}

}  // namespace

TwoLineElements ParseTle(std::string_view line1_in, std::string_view line2_in, const std::string& where1,
                         const std::string& where2, TleChecksum checksum) {
  const std::string_view l1 = CheckedLine(line1_in, '1', where1, checksum);
  const std::string_view l2 = CheckedLine(line2_in, '2', where2, checksum);
  TwoLineElements t;
  t.line1 = std::string(l1);
  t.line2 = std::string(l2);
  t.catalog_number = static_cast<int>(Integer(l1, 3, 7, "catalog number", where1, false));
  const long number2 = Integer(l2, 3, 7, "catalog number", where2, false);
  if (number2 != t.catalog_number) {
    Fail(where2, "catalog number " + std::to_string(number2) + " differs from line 1's " +
                     std::to_string(t.catalog_number));
  }
  // Epoch: two-digit year (57–99 → 1957–1999, 00–56 → 2000–2056) and day of year with fraction.
  const long yy = Integer(l1, 19, 20, "epoch year", where1, false);
  const double day = Decimal(l1, 21, 32, "epoch day", where1);
  const int year = static_cast<int>(yy < 57 ? 2000 + yy : 1900 + yy);
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  CheckRange(day, 1.0, leap ? 367.0 : 366.0, true, "epoch day", where1);
  t.epoch = UtcFromCalendar(year, 1, 1).PlusSeconds((day - 1.0) * 86400.0);
  t.mean_motion_dot_rev_day2 = Decimal(l1, 34, 43, "n-dot/2", where1);
  t.mean_motion_ddot_rev_day3 = ImpliedDecimal(l1, 45, 52, "n-ddot/6", where1);
  t.bstar_per_earth_radius = ImpliedDecimal(l1, 54, 61, "B*", where1);
  Integer(l1, 63, 63, "ephemeris type", where1, true);
  Integer(l1, 65, 68, "element set number", where1, true);

  t.inclination_deg = Decimal(l2, 9, 16, "inclination", where2);
  CheckRange(t.inclination_deg, 0.0, 180.0, false, "inclination [deg]", where2);
  t.raan_deg = Decimal(l2, 18, 25, "right ascension of the node", where2);
  CheckRange(t.raan_deg, 0.0, 360.0, false, "right ascension of the node [deg]", where2);
  {
    const std::string_view e = Columns(l2, 27, 33);
    for (char c : e) {
      if (!std::isdigit(static_cast<unsigned char>(c))) {
        Fail(where2, "eccentricity (" + ColumnText(27, 33) + ") = " + Quoted(e) +
                         ": must be 7 digits with an implied leading \"0.\" (so 0 <= e < 1)");
      }
    }
    // "0." + the digits, read as one decimal: the nearest double to the printed value (echoed as typed).
    char text[9] = {'0', '.'};
    e.copy(text + 2, 7);
    std::from_chars(text, text + 9, t.eccentricity);
  }
  t.arg_perigee_deg = Decimal(l2, 35, 42, "argument of perigee", where2);
  CheckRange(t.arg_perigee_deg, 0.0, 360.0, false, "argument of perigee [deg]", where2);
  t.mean_anomaly_deg = Decimal(l2, 44, 51, "mean anomaly", where2);
  CheckRange(t.mean_anomaly_deg, 0.0, 360.0, false, "mean anomaly [deg]", where2);
  t.mean_motion_rev_day = Decimal(l2, 53, 63, "mean motion", where2);
  if (!(t.mean_motion_rev_day > 0.0)) Fail(where2, "mean motion [rev/day] must be > 0");
  Integer(l2, 64, 68, "revolution number", where2, true);
  return t;
}

namespace {

// The non-blank lines of a catalogue one at a time, with their 1-based numbers.
class CatalogLines {
 public:
  explicit CatalogLines(std::string_view text) : text_(text) { Advance(); }
  bool done() const { return !has_; }
  std::string_view line() const { return line_; }
  int number() const { return number_; }
  void Advance() {
    has_ = false;
    while (!text_.empty()) {
      const std::size_t end = text_.find('\n');
      line_ = text_.substr(0, end);
      ++number_;
      text_.remove_prefix(end == std::string_view::npos ? text_.size() : end + 1);
      if (!Trim(line_).empty()) {
        has_ = true;
        return;
      }
    }
  }

 private:
  std::string_view text_;
  std::string_view line_;
  int number_{0};
  bool has_{false};
};

bool IsLine1(std::string_view line) { return line.substr(0, 2) == "1 "; }

}  // namespace

std::vector<TwoLineElements> ParseTleCatalog(std::string_view text, const std::string& source) {
  std::vector<TwoLineElements> out;
  auto where = [&](int n) { return source + ":" + std::to_string(n); };
  CatalogLines lines(text);
  int last_number = 0;
  while (!lines.done()) {
    std::string name;
    if (!IsLine1(lines.line())) {
      // A name line ("0 " prefix allowed, as some catalogues write it).
      std::string_view n = Trim(lines.line());
      if (n.size() > 2 && n.substr(0, 2) == "0 ") n = Trim(n.substr(2));
      if (n.size() > 69) Fail(where(lines.number()), "name line longer than 69 characters (expected a TLE name or line 1)");
      name = std::string(n);
      last_number = lines.number();
      lines.Advance();
      if (lines.done() || !IsLine1(lines.line())) {
        Fail(where(lines.done() ? last_number : lines.number()),
             "expected TLE line 1 after the name line " + QuoteForMessage(name));
      }
    }
    const std::string_view line1 = lines.line();
    const int number1 = lines.number();
    lines.Advance();
    if (lines.done()) Fail(where(number1), "TLE line 1 without a line 2");
    if (out.size() >= kMaxTleEntries) Fail(where(number1), "more than 100000 entries");
    TwoLineElements t = ParseTle(line1, lines.line(), where(number1), where(lines.number()));
    t.name = std::move(name);
    t.line_number = number1;
    out.push_back(std::move(t));
    lines.Advance();
  }
  if (out.empty()) Fail(source, "holds no element set");
  return out;
}

std::vector<TwoLineElements> ReadTleFile(const std::string& path) {
  return ParseTleCatalog(ReadInputFile(path, kMaxInputFileBytes, "TLE file"), ClipForMessage(path));
}

std::shared_ptr<const TleCatalog> ReadTleCatalog(const std::string& path) {
  // A few files at most per process (a scenario's, a campaign's): the oldest is dropped beyond that.
  constexpr std::size_t kCachedFiles = 8;
  struct Cached {
    FileStamp stamp;
    std::shared_ptr<const TleCatalog> catalog;
  };
  static std::mutex mutex;
  static std::vector<std::pair<std::string, Cached>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  FileStamp now;
  if (StampOfFile(path, &now)) {
    for (const auto& [cached_path, c] : cache) {
      if (cached_path == path && c.stamp == now) return c.catalog;
    }
  }
  FileStamp read_stamp;
  auto catalog = std::make_shared<TleCatalog>();
  catalog->path = path;
  catalog->entries =
      ParseTleCatalog(ReadInputFile(path, kMaxInputFileBytes, "TLE file", &read_stamp), ClipForMessage(path));
  for (std::size_t i = 0; i < catalog->entries.size(); ++i) {
    const std::string& name = catalog->entries[i].name;
    catalog->first_of_name.emplace(name, i);
    ++catalog->count_of_name[name];
  }
  std::erase_if(cache, [&](const auto& entry) { return entry.first == path; });
  if (cache.size() >= kCachedFiles) cache.erase(cache.begin());
  cache.push_back({path, {read_stamp, catalog}});
  return catalog;
}

namespace {

[[noreturn]] void NotFound(const std::vector<TwoLineElements>& catalog, const std::string& name, const std::string& where,
                           std::size_t count) {
  std::string names;
  for (std::size_t i = 0; i < catalog.size() && i < 10; ++i) names += (i ? ", " : "") + QuoteForMessage(catalog[i].name);
  if (catalog.size() > 10) names += ", …";
  throw InputError(where + " = " + QuoteForMessage(name) + ": " +
                   (count == 0 ? "no entry of that name in the TLE file (names: " + names + ")"
                               : "the TLE file holds " + std::to_string(count) + " entries of that name"));
}

}  // namespace

const TwoLineElements& FindTle(const std::vector<TwoLineElements>& catalog, const std::string& name,
                               const std::string& where) {
  const TwoLineElements* found = nullptr;
  std::size_t count = 0;
  for (const TwoLineElements& t : catalog) {
    if (t.name == name) {
      found = &t;
      ++count;
    }
  }
  if (count != 1) NotFound(catalog, name, where, count);
  return *found;
}

const TwoLineElements& FindTle(const TleCatalog& catalog, const std::string& name, const std::string& where) {
  const auto count = catalog.count_of_name.find(name);
  if (count == catalog.count_of_name.end() || count->second != 1) {
    NotFound(catalog.entries, name, where, count == catalog.count_of_name.end() ? 0 : count->second);
  }
  return catalog.entries[catalog.first_of_name.at(name)];
}

}  // namespace magsim
