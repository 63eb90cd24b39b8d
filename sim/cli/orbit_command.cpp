#include "orbit_command.hpp"

#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/time.hpp"
#include "sim/config/scenario_config.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/csv.hpp"
#include "sim/io/general_format.hpp"
#include "sim/io/interrupt.hpp"
#include "sim/outputs/orbit_table.hpp"

namespace magsim {
namespace {

void WriteOrbitCsv(const ScenarioConfig& c, double interval_s, std::ostream& out) {
  std::vector<std::string> header{"time_s", "utc"};
  header.insert(header.end(), kOrbitColumns.begin(), kOrbitColumns.end());
  out << CsvHeader(header);
  SampleOrbit(c, interval_s, [&](double t, UtcTime utc, std::span<const double, kOrbitValueCount> values) {
    std::vector<CsvCell> row = {t, FormatUtcIso8601(utc)};
    row.insert(row.end(), values.begin(), values.end());
    out << CsvLine(row);
  });
}

}  // namespace

void AddOrbitSubcommand(CLI::App& app) {
  struct Options {
    std::string config;
    std::vector<std::string> sets;
    double interval_s{0.0};
    std::string output;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("orbit", "Write the orbit of a scenario as CSV (inertial, Earth-fixed, geodetic)");
  cmd->add_option("config", o->config, "Scenario YAML file (its epoch, duration_s and orbit section)")->required();
  cmd->add_option("--set", o->sets, "Override a key: --set orbit.eccentricity=0.01 (repeatable)");
  CLI::Option* interval_flag = cmd->add_option(
      "--interval-s", o->interval_s,
      "Row spacing [s], in (0, duration_s] (default: output.log_interval_s, or step_s when that is 0)");
  cmd->add_option("--output", o->output, "CSV file (default stdout); appears only when complete");
  cmd->footer(
      "Columns: time_s, utc, position [km] and velocity [km/s] in the inertial frame I (for a TLE: TEME)\n"
      "and in the Earth-fixed frame E (one GMST rotation), WGS-84 latitude/longitude [deg], height [km],\n"
      "the Sun from the Earth's centre in I [km] (low-precision ephemeris, mean equator and equinox of date,\n"
      "used as I) and the satellite's illuminated fraction (environment.shadow).");
  cmd->callback([o, interval_flag] {
    // Computes before it writes: Ctrl-C ends it at once (main() installs that), removing the
    // --output temporary first.
    const ScenarioConfig c = LoadScenarioConfig(o->config, o->sets);
    // Given means given: `--interval-s 0` is outside (0, duration_s], not a request for the default.
    const double interval_s = OrbitSampleInterval(
        c, interval_flag->count() > 0 ? std::optional<double>(o->interval_s) : std::nullopt, kCommandLineArguments);
    if (o->output.empty()) {
      std::ostringstream text;  // all or nothing on stdout too
      WriteOrbitCsv(c, interval_s, text);
      std::cout << text.str();
      return;
    }
    AtomicOutputFile file(o->output);
    WriteOrbitCsv(c, interval_s, file.stream());
    file.Commit();
  });
}

}  // namespace magsim
