#pragma once
/// `magsim field`: evaluates a field model at the points of a CSV file (interface fixed by issue 2).
///
/// Input header, geodetic:   decimal_year,latitude_deg,longitude_deg,altitude_km   (WGS-84)
///               geocentric: decimal_year,latitude_deg,longitude_deg,radius_km
/// Output: the input columns, then north_nT,east_nT,down_nT,horizontal_nT,total_nT,inclination_deg,
/// declination_deg in the NED frame of the input coordinates, at full double precision.
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

namespace magsim {

struct FieldCommandOptions {
  std::string model;                 ///< name (IGRF14, WMM2025, …) or path
  int degree{0};                     ///< 0: not given
  std::string kind;                  ///< empty: not given (→ reference)
  std::string coords{"geodetic"};    ///< geodetic | geocentric
  std::string data_dir;
  std::string input{"-"};            ///< "-" = stdin
  std::string output{"-"};           ///< "-" = stdout
  bool allow_outside_validity{false};
};

/// Reads all rows (validating every one before any output), evaluates, writes.
/// Throws InputError on bad input; `input_name` is used in messages.
void RunFieldCommand(const FieldCommandOptions& options, std::istream& in, const std::string& input_name,
                     std::ostream& out);

/// Registers the subcommand; the callback does file handling and atomic output.
void AddFieldSubcommand(CLI::App& app);

}  // namespace magsim
