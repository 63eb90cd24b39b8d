#include "signals.hpp"

namespace magsim::python {

void CheckPythonSignals() {
  pybind11::gil_scoped_acquire hold;
  if (PyErr_CheckSignals() != 0) throw PythonErrorPending();
}

ProgressSink SignalCheckingProgress() {
  return [](long long) { CheckPythonSignals(); };
}

}  // namespace magsim::python
