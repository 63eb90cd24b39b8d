#include "field_command.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <functional>
#include <sstream>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "fieldmodels/field_model.hpp"
#include "fieldmodels/frames.hpp"
#include "core/input_error.hpp"
#include "core/input_file.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/csv.hpp"
#include "sim/io/general_format.hpp"
#include "environment/truncation_error.hpp"
#include "fieldmodels/point_fields.hpp"
#include "sim/cli/field_request.hpp"

namespace magsim {
namespace {

struct Row {
  std::string text;  // the input line as given (echoed)
  int line;          // its line number in the input (for messages)
  double year;
  double lat_deg, lon_deg, height_or_radius_km;
};

std::string Trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(Trim(std::string_view(line).substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

/// The input header, which is also the output's first four columns.
std::string InputHeader(PointCoordinates coords) {
  return std::string("decimal_year,latitude_deg,longitude_deg,") + HeightColumnName(coords);
}

std::vector<Row> ReadRows(std::istream& in, const std::string& name, PointCoordinates coords) {
  const std::string expected = InputHeader(coords);
  const std::vector<std::string> column_names = SplitCsv(expected);
  const auto rules = PointColumnRules(coords);
  std::string line;
  int line_number = 0;
  bool have_header = false;
  std::vector<Row> rows;
  auto fail = [&](const std::string& rule) { throw InputError(name + ":" + std::to_string(line_number) + ": " + rule); };
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (Trim(line).empty()) continue;
    const auto cells = SplitCsv(line);
    if (!have_header) {
      std::string header;
      for (std::size_t i = 0; i < cells.size(); ++i) header += (i ? "," : "") + cells[i];
      if (header != expected) {
        fail("header " + QuoteForMessage(header) + " does not match the expected \"" + expected + "\" for --coords " +
             (coords == PointCoordinates::kGeodetic ? "geodetic" : "geocentric"));
      }
      have_header = true;
      continue;
    }
    if (cells.size() != 4) fail("expected 4 comma-separated values, found " + std::to_string(cells.size()));
    double v[4];
    for (int i = 0; i < 4; ++i) {
      const auto& c = cells[i];
      const auto [ptr, ec] = std::from_chars(c.data(), c.data() + c.size(), v[i]);
      if (c.empty() || ec != std::errc() || ptr != c.data() + c.size() || !std::isfinite(v[i])) {
        fail(column_names[i] + " = " + QuoteForMessage(c) + ": not a finite number");
      }
    }
    // The checked columns: year, latitude, height or radius (the longitude only has to be finite).
    for (const auto& [column, rule] : {std::pair{0, rules[0]}, {1, rules[1]}, {3, rules[2]}}) {
      if (!(v[column] >= rule.min && v[column] <= rule.max)) {
        fail(column_names[column] + " = " + ClipForMessage(cells[column]) + ": " + RangeRule(rule));
      }
    }
    rows.push_back({Trim(line), line_number, v[0], v[1], v[2], v[3]});
  }
  if (in.bad()) fail("read error");
  if (!have_header) throw InputError(name + ": empty input (expected the header line \"" + expected + "\")");
  return rows;
}

/// The model of `--model`, its errors (unknown name, missing or malformed file) naming the flag.
std::shared_ptr<const CoefficientModel> LoadModelFlag(const std::string& model, const std::string& data_dir) {
  try {
    return LoadModel(model, data_dir);
  } catch (const InputError& e) {
    throw InputError("--model " + ClipForMessage(model) + ": " + e.what());
  }
}

/// `--output`: "-" is standard output; a path is written atomically (nothing appears if `fill` throws).
void WriteOutput(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  if (path == "-") {
    fill(std::cout);
    std::cout.flush();
    return;
  }
  AtomicOutputFile out(path);
  fill(out.stream());
  out.Commit();
}

}  // namespace

void RunFieldCommand(const FieldCommandOptions& o, std::istream& in, const std::string& input_name,
                     std::ostream& out) {
  const PointCoordinates coords = ParsePointCoordinates(o.coords, kCommandLineArguments);
  // `--degree 0` has always meant "not given" (the full model), as the option's default.
  const std::optional<int> degree = o.degree != 0 ? std::optional<int>(o.degree) : std::nullopt;
  GeomagneticField field =
      MakeRequestedField({o.model, degree, o.kind, o.data_dir, o.allow_outside_validity}, kCommandLineArguments);
  const std::vector<Row> rows = ReadRows(in, input_name, coords);
  // A year outside the model's validity window is bad input too: reject it before any output.
  if (!o.allow_outside_validity) {
    for (const Row& row : rows) {
      if (field.model().IsValidAt(row.year)) continue;
      try {
        field.SetDecimalYear(row.year);
      } catch (const InputError& e) {
        // Name the row: the year came from it.
        throw InputError(input_name + ":" + std::to_string(row.line) + ": decimal_year = " + FormatDouble(row.year) +
                         ": " + OutsideValidityRule(e.what(), kCommandLineArguments));
      }
    }
  }

  out << InputHeader(coords) << ",north_nT,east_nT,down_nT,horizontal_nT,total_nT,inclination_deg,declination_deg\n";
  std::vector<double> columns[4];
  for (auto& c : columns) c.reserve(rows.size());
  for (const Row& row : rows) {
    columns[0].push_back(row.year);
    columns[1].push_back(row.lat_deg);
    columns[2].push_back(row.lon_deg);
    columns[3].push_back(row.height_or_radius_km);
  }
  const auto column = [&](int i) { return StridedDoubles{reinterpret_cast<const char*>(columns[i].data())}; };
  const FieldPoints points{coords, rows.size(), column(0), column(1), column(2), column(3)};
  FieldAtPoints(field, points, [&](const PointFieldBlock& block) {
    for (std::size_t k = 0; k < block.B_N_T.size(); ++k) {
      const Row& row = rows[block.first + k];
      const Eigen::Vector3d& B_N = block.B_N_T[k];
      const MagneticElements e = ElementsFromNed(B_N);
      const double values[] = {B_N.x() * kNanoteslaPerTesla, B_N.y() * kNanoteslaPerTesla, B_N.z() * kNanoteslaPerTesla,
                               e.horizontal_T * kNanoteslaPerTesla, e.total_T * kNanoteslaPerTesla,
                               e.inclination_rad * kRadToDeg,       e.declination_rad * kRadToDeg};
      // The ranges above and the readers' coefficient bounds make this unreachable; if it is reached
      // anyway, no number is better than a nan in the output.
      for (double v : values) {
        if (!std::isfinite(v)) {
          throw InputError(input_name + ":" + std::to_string(row.line) + ": the field is not finite at this point");
        }
      }
      const std::vector<CsvCell> cells(std::begin(values), std::end(values));
      out << row.text << ',' << CsvLine(cells);  // the input columns as given, then the field
    }
  });
}

int RunRecommendDegree(const RecommendDegreeOptions& o, std::ostream& out) {
  constexpr double kMaxRecommendSamples = 1e6;  // about 3 s of evaluations at all 13 degrees
  auto check = [](bool ok, const std::string& flag, double value, const std::string& rule) {
    if (!ok) throw InputError(flag + " " + FormatDouble(value) + ": " + rule);
  };
  check(std::isfinite(o.max_error_nT) && o.max_error_nT > 0.0, "--max-error-nT", o.max_error_nT, "must be > 0");
  check(std::isfinite(o.altitude_km) && o.altitude_km >= 0.0 && o.altitude_km <= 40000.0, "--altitude-km",
        o.altitude_km, "must be within [0, 40000]");
  check(o.inclination_deg >= 0.0 && o.inclination_deg <= 180.0, "--inclination-deg", o.inclination_deg,
        "must be within [0, 180]");
  check(std::isfinite(o.raan_deg), "--raan-deg", o.raan_deg, "must be finite");
  check(o.orbits > 0.0 && o.orbits <= 1000.0, "--orbits", o.orbits, "must be within (0, 1000]");
  check(o.step_s > 0.0 && o.step_s <= 3600.0, "--step-s", o.step_s, "must be within (0, 3600]");
  const UtcTime epoch = ParseUtcIso8601(o.epoch, "--epoch");
  const ModelSet models(LoadModelFlag(o.model, o.data_dir), DecimalYear(epoch));
  const OrbitTrackSpec spec{o.altitude_km * 1000.0, o.inclination_deg * kDegToRad, o.raan_deg * kDegToRad, 0.0, epoch};
  const double period_s = OrbitPeriod_s(spec);
  // Each sample is evaluated at every degree: bound the work and the track's memory before sampling.
  const double samples = o.orbits * period_s / o.step_s;
  if (!(samples <= kMaxRecommendSamples)) {
    throw InputError("--step-s " + FormatDouble(o.step_s) + " with --orbits " + FormatDouble(o.orbits) + ": " +
                     FormatDouble(std::ceil(samples)) + " samples along the orbit; at most 1e6 (raise --step-s or " +
                     "lower --orbits)");
  }
  const OrbitTrack track =
      SampleOrbitTrack(spec, UniformTimes(o.step_s, StepsToCover(o.orbits * period_s, o.step_s)));
  const int full = models.model().max_degree();
  std::vector<int> degrees;
  for (int n = 1; n <= full; ++n) degrees.push_back(n);
  const std::vector<TruncationErrors> errors = TruncationErrorsAlongTrack(models, track, full, degrees);
  const double budget_T = o.max_error_nT * kTeslaPerNanotesla;
  out << "degree,max_vector_error_nT,max_intensity_error_nT,max_intensity_error_percent,meets_budget\n";
  for (const TruncationErrors& e : errors) {
    out << CsvLine({e.degree, e.max_vector_error_T * kNanoteslaPerTesla, e.max_intensity_error_T * kNanoteslaPerTesla,
                    e.max_intensity_error_percent, e.max_vector_error_T <= budget_T ? "yes" : "no"});
  }
  return LowestDegreeWithin(errors, budget_T);  // ≥ 1: the full degree has zero error
}

void AddFieldSubcommand(CLI::App& app) {
  auto options = std::make_shared<FieldCommandOptions>();
  auto recommend = std::make_shared<RecommendDegreeOptions>();
  auto recommend_flag = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("field", "Evaluate a geomagnetic field model at the points of a CSV file");
  cmd->footer(
      "Input CSV (stdin by default) starts with the header\n"
      "  decimal_year,latitude_deg,longitude_deg,altitude_km   (--coords geodetic, WGS-84)\n"
      "  decimal_year,latitude_deg,longitude_deg,radius_km     (--coords geocentric)\n"
      "Ranges: decimal_year in [1000, 3000] (and the model's validity window unless\n"
      "--allow-outside-validity), latitude_deg in [-90, 90], altitude_km in [-1000, 40000],\n"
      "radius_km in [5371.2, 46378.137]; other rows are refused (file:line, exit status 2).\n"
      "Output CSV repeats the input columns and adds north_nT,east_nT,down_nT,horizontal_nT,total_nT,\n"
      "inclination_deg,declination_deg in the NED frame of the input coordinates.\n"
      "Example:\n"
      "  printf 'decimal_year,latitude_deg,longitude_deg,altitude_km\\n2025.5,51.5,-0.1,500\\n' |\n"
      "    magsim field --model IGRF14");
  cmd->add_option("--model", options->model, "Model name (IGRF12, IGRF13, IGRF14, WMM2010 … WMM2025) or a .SHC/.COF path")
      ->required();
  auto* degree = cmd->add_option("--degree", options->degree, "Truncate the expansion at degree N");
  auto* kind = cmd->add_option("--kind", options->kind, "Named truncation: centered_dipole, dipole, quadrupole, octupole, sedecimupole")
      ->excludes(degree);
  cmd->add_option("--coords", options->coords, "Input coordinates: geodetic (default) or geocentric")
      ->check(CLI::IsMember({"geodetic", "geocentric"}));
  cmd->add_option("--data-dir", options->data_dir, "Directory holding igrf/ and wmm/ (searched first)");
  cmd->add_option("--input", options->input, "Input CSV file (default: stdin)");
  cmd->add_option("--output", options->output, "Output CSV file (default: stdout); written only if every row is valid");
  cmd->add_flag("--allow-outside-validity", options->allow_outside_validity,
                "Extrapolate outside the model's validity window (with a warning) instead of failing");
  CLI::Option* rec = cmd->add_flag("--recommend-degree", *recommend_flag,
                                   "Instead of evaluating points: print the truncation error of every degree along a "
                                   "circular orbit and the lowest degree within --max-error-nT (stderr)");
  rec->excludes(degree)->excludes("--kind")->excludes("--input")->excludes("--coords");
  cmd->add_option("--max-error-nT", recommend->max_error_nT,
                  "--recommend-degree: budget on max |B_N - B_full| along the orbit [nT]")
      ->needs(rec);
  cmd->add_option("--altitude-km", recommend->altitude_km, "--recommend-degree: circular orbit altitude [km] (500)")
      ->needs(rec);
  cmd->add_option("--inclination-deg", recommend->inclination_deg, "--recommend-degree: inclination [deg] (60)")
      ->needs(rec);
  cmd->add_option("--raan-deg", recommend->raan_deg, "--recommend-degree: node at the epoch [deg] (0)")->needs(rec);
  cmd->add_option("--epoch", recommend->epoch, "--recommend-degree: UTC ISO-8601 start (2025-01-01T00:00:00Z)")
      ->needs(rec);
  cmd->add_option("--orbits", recommend->orbits, "--recommend-degree: orbits sampled (15, about one day)")->needs(rec);
  cmd->add_option("--step-s", recommend->step_s,
                  "--recommend-degree: sample step [s] (10; at most 1e6 samples over --orbits)")
      ->needs(rec);
  cmd->callback([options, recommend, recommend_flag, degree, kind] {
    // Given means given: `--degree 0` or `--kind ''` is refused, not taken for "the full model".
    if (degree->count() > 0 && options->degree < 1) {
      throw InputError("--degree " + std::to_string(options->degree) + ": must be ≥ 1");
    }
    if (kind->count() > 0 && options->kind.empty()) throw InputError("--kind '': name a truncation (omit --kind for the full model)");
    // Ctrl-C ends the command at once (it may be blocked reading stdin) and removes the temporary
    // of --output first: main() installs that.
    if (*recommend_flag) {
      recommend->model = options->model;
      recommend->data_dir = options->data_dir;
      if (recommend->max_error_nT == 0.0) throw InputError("--recommend-degree needs --max-error-nT X (X > 0)");
      int degree = 0;
      WriteOutput(options->output, [&](std::ostream& out) { degree = RunRecommendDegree(*recommend, out); });
      std::cerr << "recommended degree: " << degree << " (lowest with max |B_N - B_full| <= "
                << FormatDouble(recommend->max_error_nT) << " nT)\n";
      return;
    }
    // Read whole and bounded, a file (regular only) or standard input alike: /dev/zero or an endless
    // pipe is refused at the cap instead of exhausting memory.
    const bool from_stdin = options->input == "-";
    const std::string input_name = from_stdin ? "<stdin>" : ClipForMessage(options->input);
    std::istringstream in(from_stdin ? ReadInputDescriptor(STDIN_FILENO, kMaxInputFileBytes, input_name, "input CSV")
                                     : ReadInputFile(options->input, kMaxInputFileBytes, "input CSV"));
    WriteOutput(options->output, [&](std::ostream& out) { RunFieldCommand(*options, in, input_name, out); });
  });
}

}  // namespace magsim
