#pragma once
/// magsim.run and magsim.orbit: a scenario (a YAML file's path, or a dict) loaded by the CLI's loader
/// (sim/config/scenario_config.hpp) and run by the CLI's driver (sim/outputs/run_writer.hpp when an
/// output directory is given, sim/engine/closed_loop.hpp RunClosedLoop otherwise), so the numbers
/// are the CLI's. The loop logs are kept in memory in the CSV's columns and units (value · scale of
/// each LogColumn, the product the CSV writer formats), so that with output.log_digits 17 they equal
/// the CSV's numbers bit for bit.
#include <pybind11/pybind11.h>

namespace magsim::python {

void BindRun(pybind11::module_& m);

}  // namespace magsim::python
