// magsim: the command-line entry point. It only parses and dispatches; each subcommand lives in its
// own file and registers itself here. Exit statuses: 0 success (and --help, --version); 2 bad input
// (InputError or a CLI11 parse error: the message names the file:line:col, key or flag); 3 an
// internal error (any other exception: a bug or an exhausted resource, never bad input);
// 128 + signal (130 SIGINT, 143 SIGTERM) when interrupted.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "core/input_error.hpp"
#include "sim/cli/field_command.hpp"
#include "sim/io/interrupt.hpp"
#include "sim/montecarlo/mc_command.hpp"
#include "sim/cli/orbit_command.hpp"
#include "sim/cli/reference_command.hpp"
#include "sim/cli/run_command.hpp"
#include "sim/studies/study_command.hpp"
#include "sim/io/version.hpp"

int main(int argc, char** argv) {
  // First of all: a signal in any phase (parsing the flags or a configuration, setting up, writing)
  // kills at once after removing the temporaries; the simulation loops make themselves safe points.
  magsim::InstallInterruptHandlers(magsim::InterruptMode::kRemoveTemporariesAndDie);
  CLI::App app{"magsim — closed-loop magnetic attitude-control simulator for LEO spacecraft"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("magsim ") + magsim::kMagsimVersion);
  magsim::AddFieldSubcommand(app);
  magsim::AddRunSubcommand(app);
  magsim::AddOrbitSubcommand(app);
  magsim::AddMonteCarloSubcommand(app);
  magsim::AddStudySubcommand(app);
  magsim::AddReferenceSubcommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or --help / --version) and returns its own code, which differs per
    // kind of error (105 for a failed check, 106 for a bad conversion, …). A bad flag is an input
    // error like any other: status 2.
    const int cli11_status = app.exit(e);
    return cli11_status == 0 ? 0 : 2;
  } catch (const magsim::Interrupted& e) {
    std::fprintf(stderr, "\nmagsim: %s\n", e.what());
    return 128 + magsim::InterruptSignal();
  } catch (const magsim::InputError& e) {
    std::fprintf(stderr, "magsim: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "magsim: internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}
