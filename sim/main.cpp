// magsim: the command-line entry point. It only parses and dispatches; each subcommand lives in its
// own file and registers itself here.
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "fieldmodels/input_error.hpp"
#include "sim/field_command.hpp"
#include "sim/interrupt.hpp"
#include "sim/montecarlo/mc_command.hpp"
#include "sim/orbit_command.hpp"
#include "sim/run_command.hpp"
#include "sim/studies/study_command.hpp"
#include "sim/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"magsim — closed-loop magnetic attitude-control simulator for LEO spacecraft"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("magsim ") + magsim::kMagsimVersion);
  magsim::AddFieldSubcommand(app);
  magsim::AddRunSubcommand(app);
  magsim::AddOrbitSubcommand(app);
  magsim::AddMonteCarloSubcommand(app);
  magsim::AddStudySubcommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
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
