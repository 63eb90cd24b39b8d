#pragma once
/// Two-line element sets (TLE), the NORAD text format of Hoots & Roehrich, Spacetrack Report No. 3
/// (1980), Section 12 / Vallado et al., AIAA 2006-6753, Appendix A (column layout), and the 3-line
/// catalogue files that put a name line before each pair.
///
/// Units as the format stores them: angles [deg], mean motion [rev/day], n-dot/2 [rev/day²],
/// n-ddot/6 [rev/day³], B* [1/Earth radii]. The epoch is UTC (two-digit years 57–99 → 19xx, 00–56 → 20xx).
///
/// Never returns a partially parsed set: every rule broken throws InputError naming `where`
/// (e.g. "sats.tle:7") and the rule: a line must be exactly 69 characters (a trailing CR or trailing
/// blanks are dropped first), start with "1 " / "2 ", carry its modulo-10 checksum in column 69
/// (digits count their value, '-' counts 1), agree on the catalogue number, and hold numbers where
/// the columns say. The eccentricity field is 7 digits with an implied "0.", so 0 ≤ e < 1 by form.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/time.hpp"

namespace magsim {

struct TwoLineElements {
  std::string name;                 ///< name line of a 3-line file ("" for a bare pair)
  std::string line1, line2;         ///< the two lines as given (69 characters each)
  int line_number{0};               ///< line of line 1 in its catalogue (0 for a pair given inline) [-]
  int catalog_number{0};            ///< NORAD number, columns 3–7 [-]
  UtcTime epoch;                    ///< epoch of the mean elements [UTC]
  double mean_motion_dot_rev_day2{0.0};   ///< n-dot / 2 (not used by SGP4) [rev/day²]
  double mean_motion_ddot_rev_day3{0.0};  ///< n-ddot / 6 (not used by SGP4) [rev/day³]
  double bstar_per_earth_radius{0.0};     ///< B* drag term [1/Earth radii]
  double inclination_deg{0.0};      ///< i [deg]
  double raan_deg{0.0};             ///< Ω [deg]
  double eccentricity{0.0};         ///< e [-], 0 ≤ e < 1
  double arg_perigee_deg{0.0};      ///< ω [deg]
  double mean_anomaly_deg{0.0};     ///< M [deg]
  double mean_motion_rev_day{0.0};  ///< n, Kozai mean motion [rev/day]
};

/// Whether `ParseTle` verifies the checksums. Only the official verification set needs `kSkip`
/// (five of its lines carry deliberately wrong checksums).
enum class TleChecksum { kVerify, kSkip };

/// Parses one pair. `where1` / `where2` name the lines in messages ("file:line" or a YAML key).
/// Throws InputError (see the header comment for the rules).
TwoLineElements ParseTle(std::string_view line1, std::string_view line2, const std::string& where1,
                         const std::string& where2, TleChecksum checksum = TleChecksum::kVerify);

/// Parses a whole catalogue: 3-line entries (name, line 1, line 2) or bare 2-line pairs, blank lines
/// ignored. `source` names the text in messages (`source:line: rule`). Throws InputError for a bad
/// line, a missing line 2, or an empty catalogue. At most kMaxTleEntries entries. One pass over the
/// text, no per-line index: linear in its size.
std::vector<TwoLineElements> ParseTleCatalog(std::string_view text, const std::string& source);
inline constexpr std::size_t kMaxTleEntries = 100000;

/// Reads (ReadInputFile: a regular file of at most 64 MiB) and parses `path` (ParseTleCatalog).
std::vector<TwoLineElements> ReadTleFile(const std::string& path);

/// A parsed catalogue file with an index of its names, for lookups in constant time.
struct TleCatalog {
  std::string path;                                ///< as read
  std::vector<TwoLineElements> entries;            ///< in file order
  std::unordered_map<std::string, std::size_t> first_of_name;  ///< name → index of its first entry
  std::unordered_map<std::string, std::size_t> count_of_name;  ///< name → entries of that name
};

/// The catalogue in `path`, read and parsed once per process while the file stays the same (device,
/// inode, size and modification time, checked by a stat at every call): every run of a Monte Carlo
/// campaign, and every value of its `tle_catalog` dispersion, looks its entry up in the one parse
/// instead of reading the file again. Thread-safe. Throws InputError as ReadTleFile.
std::shared_ptr<const TleCatalog> ReadTleCatalog(const std::string& path);

/// The entry whose name (trimmed) equals `name`; InputError naming `where` and listing up to ten names
/// when there is none or more than one. Names are quoted clipped (ClipForMessage).
const TwoLineElements& FindTle(const std::vector<TwoLineElements>& catalog, const std::string& name,
                               const std::string& where);
/// The same lookup through the catalogue's index.
const TwoLineElements& FindTle(const TleCatalog& catalog, const std::string& name, const std::string& where);

}  // namespace magsim
