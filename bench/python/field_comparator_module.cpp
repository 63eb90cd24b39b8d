// _magsim_bench: the C++ comparators of magsim.field, callable inside the Python process
// (python/bench/bench_python.py; docs/python.md "Speed"). Benchmarking only, never installed.
//
//   FieldBatch(degree).run(passes)                BM_FieldBatch/<degree>'s pass `passes` times
//   GeodeticNed(degree, points).run(passes)       BM_FieldGeodeticNed/<degree>'s pass, at `points` points
// Each run returns the CPU time of the calling thread per point [s] (clock_gettime with
// CLOCK_THREAD_CPUTIME_ID, the clock of Google Benchmark's CPU time and of Python's
// time.thread_time), with the GIL released so that no other Python thread waits on it. The set-up
// (model file, points, first-touch of the workspaces) happens in the constructor, outside the timing.
#include <pybind11/pybind11.h>

#include <ctime>
#include <memory>
#include <stdexcept>

#include "bench/field_bench_work.hpp"

namespace {
namespace py = pybind11;

double ThreadCpuSeconds() {
  timespec t{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) != 0) throw std::runtime_error("clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// `passes` passes of `work`, CPU seconds per point.
template <class Work>
double CpuSecondsPerPoint(Work& work, int passes) {
  if (passes < 1) throw py::value_error("passes: must be at least 1");
  py::gil_scoped_release release;
  const double start = ThreadCpuSeconds();
  for (int i = 0; i < passes; ++i) work.Pass();
  const double elapsed = ThreadCpuSeconds() - start;
  return elapsed / (static_cast<double>(passes) * static_cast<double>(work.points_per_pass()));
}

int CheckedDegree(int degree) {
  if (degree < 1 || degree > 13) throw py::value_error("degree: must be within [1, 13] (IGRF-14's degrees)");
  return degree;
}

}  // namespace

PYBIND11_MODULE(_magsim_bench, m) {
  m.doc() = "magsim's C++ field benchmarks, run in-process (benchmarking only; bench/field_bench_work.hpp)";
  using magsim::bench::FieldBatchWork;
  using magsim::bench::GeodeticNedWork;
  py::class_<FieldBatchWork>(m, "FieldBatch")
      .def(py::init([](int degree) {
             auto work = std::make_unique<FieldBatchWork>(CheckedDegree(degree));
             work->Pass();  // the coefficients' and points' first touch, outside any timing
             return work;
           }),
           py::arg("degree"))
      .def_property_readonly("points_per_pass", &FieldBatchWork::points_per_pass)
      .def("run", &CpuSecondsPerPoint<FieldBatchWork>, py::arg("passes"),
           "CPU seconds of this thread per point over `passes` passes of BM_FieldBatch's loop body");
  py::class_<GeodeticNedWork>(m, "GeodeticNed")
      .def(py::init([](int degree, long points) {
             if (points < 1 || points > 100'000'000) throw py::value_error("points: must be within [1, 1e8]");
             return std::make_unique<GeodeticNedWork>(CheckedDegree(degree), static_cast<std::size_t>(points));
           }),
           py::arg("degree"), py::arg("points"))
      .def_property_readonly("points_per_pass", &GeodeticNedWork::points_per_pass)
      .def("run", &CpuSecondsPerPoint<GeodeticNedWork>, py::arg("passes"),
           "CPU seconds of this thread per point over `passes` passes of BM_FieldGeodeticNed's loop body");
}
