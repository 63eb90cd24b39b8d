#pragma once
/// `magsim orbit CONFIG.yaml [--set KEY=VALUE]... [--interval-s S] [--output FILE]`: the orbit of a
/// scenario as CSV, from the epoch to epoch + duration_s, for plotting or for comparison with another
/// propagator. Columns (header with units): time, UTC, position and velocity in I and in E
/// (v_E = R_EI (v_I − ω_E ẑ × r_I), ω_E the IAU-1982 GMST rate), WGS-84 geodetic latitude,
/// longitude and height. Every value is checked finite before anything is written; --output appears
/// only when complete (sim/io/atomic_file.hpp).
#include <CLI/CLI.hpp>

namespace magsim {

void AddOrbitSubcommand(CLI::App& app);

}  // namespace magsim
