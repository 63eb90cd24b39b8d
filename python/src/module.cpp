// magsim._magsim: the extension module under the Python package `magsim` (python/magsim/__init__.py
// holds the public API, its argument handling and docstrings; this module only crosses into C++).
// Exceptions: magsim::InputError (bad input, the CLI's exit status 2) becomes magsim.InputError, a
// ValueError, with the text the CLI prints after "magsim: error: ".
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/input_error.hpp"
#include "fieldmodels/model_catalog.hpp"
#include "sim/io/version.hpp"
#include "field_binding.hpp"
#include "mc_binding.hpp"
#include "run_binding.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_magsim, m) {
  m.doc() = "magsim's C++ core (use the package magsim, not this module)";
  m.attr("__version__") = magsim::kMagsimVersion;
  py::register_exception<magsim::InputError>(m, "InputError", PyExc_ValueError);
  m.def("_set_installed_data_dir", &magsim::SetInstalledDataDir, py::arg("directory"),
        "The installation's data directory, found by the package from its own location.");
  m.def("data_search_path", &magsim::DataSearchPath, py::arg("data_dir") = std::string(),
        "The directories searched for a model name, in order.");
  magsim::python::BindField(m);
  magsim::python::BindRun(m);
  magsim::python::BindMonteCarlo(m);
}
