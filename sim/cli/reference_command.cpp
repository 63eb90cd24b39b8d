#include "reference_command.hpp"

#include <iostream>

#include "sim/config/scenario_config.hpp"

namespace magsim {

void AddReferenceSubcommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("config-reference",
                                     "Print the reference of every scenario key (Markdown: docs/configuration.md)");
  cmd->footer("Generated from the same field lists the YAML loader reads; the CTest case configuration_doc\n"
              "fails when docs/configuration.md differs (update it with: magsim config-reference > docs/configuration.md).");
  cmd->callback([] { std::cout << ConfigurationReference(); });
}

}  // namespace magsim
