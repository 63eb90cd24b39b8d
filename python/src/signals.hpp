#pragma once
/// Running C++ without the GIL, and Ctrl-C. While magsim computes, the interpreter lock is released so
/// that other Python threads run (and may run magsim too). Python handles SIGINT itself: its handler
/// only sets a flag, which PyErr_CheckSignals() turns into KeyboardInterrupt. A long computation polls
/// it from its progress callback (every kProgressIntervalSteps steps), taking the GIL for that moment;
/// a pending exception stops the computation by a C++ exception that unwinds it (nothing is written:
/// the outputs are staged) and is raised in Python once the GIL is held again.
#include <exception>
#include <utility>

#include <pybind11/pybind11.h>

#include "sim/engine/closed_loop.hpp"

namespace magsim::python {

/// Thrown out of C++ when a Python exception (KeyboardInterrupt) is pending in this thread.
struct PythonErrorPending : std::exception {
  const char* what() const noexcept override { return "a Python exception is pending"; }
};

/// Takes the GIL, runs the Python signal handlers (only in the main thread; elsewhere a no-op) and
/// throws PythonErrorPending if one raised. For the progress callbacks of the C++ loops.
void CheckPythonSignals();

/// A progress callback that calls CheckPythonSignals (the steps done are not shown).
ProgressSink SignalCheckingProgress();

/// Calls `f()` with the GIL released; a PythonErrorPending from it becomes the pending Python error.
template <class F>
auto WithoutGil(F&& f) -> decltype(f()) {
  try {
    pybind11::gil_scoped_release release;
    return std::forward<F>(f)();
  } catch (const PythonErrorPending&) {
    throw pybind11::error_already_set();  // the GIL is held again here: release's scope has ended
  }
}

}  // namespace magsim::python
