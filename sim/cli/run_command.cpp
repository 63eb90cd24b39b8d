#include "run_command.hpp"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "sim/io/interrupt.hpp"
#include "sim/outputs/run_outputs.hpp"
#include "sim/outputs/run_writer.hpp"

namespace magsim {

void AddRunSubcommand(CLI::App& app) {
  struct Options {
    std::string config;
    std::vector<std::string> sets;
    std::string output;
    bool quiet{false};
    bool check{false};
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("run", "Run the closed-loop maneuver of a YAML scenario (ideal / dipole / igrf loops)");
  cmd->add_option("config", o->config, "Scenario YAML file, e.g. configs/paper_maneuver.yaml")->required();
  cmd->add_option("--set", o->sets, "Override a key: --set orbit.altitude_km=600 (repeatable)");
  cmd->add_option("--output", o->output, "Output directory (default results/runs/<config-name>/)");
  cmd->add_flag("--quiet", o->quiet, "Do not print the effort table or the progress of long runs");
  cmd->add_flag("--check", o->check,
                "Validate the configuration (keys, model files, validity over the run) and print the resolved "
                "scenario as JSON; run nothing, write no file");
  cmd->footer(
      "Writes <loop>.csv logs (a row every output.log_interval_s, numbers with output.log_digits\n"
      "significant digits: 9 by default, 17 = lossless), summary.json and summary.csv. Each file\n"
      "appears only when complete. The penalty is 100 (E_dipole - E_igrf) / E_igrf; summary.json's\n"
      "penalties block compares every allocation loop with penalty.reference (default igrf).\n"
      "Sensor keys (README table): sensors.magnetometer.{noise_nT, bias_nT, misalignment_deg,\n"
      "scale_factor, resolution_nT, range_nT, rod_coupling_nT_per_Am2}, sensors.attitude.noise_deg,\n"
      "seed; rods: actuators.rods.{axes, max_dipole_Am2, resolution_Am2, duty_cycle}; allocation.method\n"
      "eq24 | least_squares | cross_product; a loop {name, actuation: allocation, field: magnetometer}.\n"
      "Ctrl-C stops a run cleanly: nothing is written and the exit status is 130.\n"
      "Flight modes (configs/detumble_then_point.yaml): `modes:` lists {name, law: bdot|pd, exit:\n"
      "{rate_below_deg_s, for_s, frame: inertial|orbital}, max_duration_s}, flown in order by every loop;\n"
      "`bdot:` {variant: classic|normalized|bang_bang, gain: number|avanzini_giulietti}; `unloading:`\n"
      "{method: cross_product|pitch_offset, gain_per_s, target_momentum_Nms, max_offset_deg} unloads the\n"
      "wheel in pd modes: cross_product adds the dumping dipole (the PD cancels it), pitch_offset offsets\n"
      "the PD's pitch reference by at most max_offset_deg so that gravity gradient unloads (needs\n"
      "gravity_gradient: true). With modes the logs gain a `mode` column and summary.json per-loop\n"
      "`modes` and `detumble_time_s`.\n"
      "Every key has a documented range (README, Configuration). A bad or duplicate key exits with\n"
      "status 2 and names file:line:column (or the --set flag), the key and the rule.");
  cmd->callback([o] {
    // Ctrl-C: main() makes it kill at once (removing temporaries) while the scenario is read and the
    // outputs are written; RunAndWrite stops the simulation loop cleanly (sim/io/interrupt.hpp).
    const ScenarioConfig config = LoadScenarioConfig(o->config, o->sets);
    if (o->check) {
      WriteCheckJson(config, CheckScenario(config), std::cout);
      return;
    }
    const std::string dir = o->output.empty() ? "results/runs/" + config.name : o->output;
    RunOutputs outputs;
    const RunSummary summary = RunAndWrite(config, dir, &outputs, !o->quiet);
    for (const std::string& stale : outputs.stale_logs) {
      std::cerr << "warning: " << stale << " is a loop log of an earlier run (not written by this one)\n";
    }
    if (!o->quiet) {
      PrintEffortTable(config, summary, std::cout);
      std::cout << "\nwrote " << outputs.files.size() << " files to " << dir << "/\n";
    }
  });
}

}  // namespace magsim
