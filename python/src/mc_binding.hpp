#pragma once
/// magsim.mc: a Monte Carlo campaign as `magsim mc` runs it (sim/montecarlo/campaign.hpp), on threads
/// without the GIL, into a directory (the package passes a temporary one when the caller gives none
/// and reads runs.csv and summary.json back). Ctrl-C: no new run starts, the runs under way are
/// journalled, KeyboardInterrupt is raised.
#include <pybind11/pybind11.h>

namespace magsim::python {

void BindMonteCarlo(pybind11::module_& m);

}  // namespace magsim::python
