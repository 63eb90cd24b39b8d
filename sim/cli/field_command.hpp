#pragma once
/// `magsim field`: evaluates a field model at the points of a CSV file.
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

/// `magsim field --recommend-degree`: the lowest truncation degree of `model` whose field stays within
/// an error budget along a circular orbit (environment/truncation_error.hpp). The error of degree N is
/// max over the samples of |B_N − B_full| (vector difference, nT), the full-degree file being the truth.
struct RecommendDegreeOptions {
  std::string model;
  std::string data_dir;
  double max_error_nT{0.0};          ///< budget on max |B_N − B_full| [nT], > 0
  double altitude_km{500.0};
  double inclination_deg{60.0};
  double raan_deg{0.0};
  std::string epoch{"2025-01-01T00:00:00Z"};
  double orbits{15.0};
  double step_s{10.0};
};

/// Writes one CSV row per degree (degree,max_vector_error_nT,max_intensity_error_nT,
/// max_intensity_error_percent,meets_budget) and returns the recommended degree. Throws InputError.
int RunRecommendDegree(const RecommendDegreeOptions& options, std::ostream& out);

/// Registers the subcommand; the callback does file handling and atomic output.
void AddFieldSubcommand(CLI::App& app);

}  // namespace magsim
