#include "run_binding.hpp"

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "sim/config/scenario_config.hpp"
#include "sim/engine/closed_loop.hpp"
#include "sim/io/yaml_reader.hpp"
#include "sim/outputs/orbit_table.hpp"
#include "sim/outputs/run_outputs.hpp"
#include "sim/outputs/run_writer.hpp"
#include "python_yaml.hpp"
#include "signals.hpp"

namespace magsim::python {
namespace py = pybind11;
namespace {

// How a dict configuration is named in messages and in summary.json's config_file.
constexpr const char* kDictDocument = "<dict>";

// A path (str) is loaded as `magsim run PATH` loads it; a dict as that file's content would be,
// relative paths in it taken from the working directory.
ScenarioConfig LoadScenario(py::handle config, const std::vector<std::string>& sets) {
  if (py::isinstance<py::dict>(config)) {
    YAML::Node root = YamlFromPython(config, kDictDocument);
    return WithoutGil([&] { return LoadScenarioConfigFromNode(root, {kDictDocument, "dict", ""}, sets); });
  }
  const std::string path = config.cast<std::string>();
  return WithoutGil([&] { return LoadScenarioConfig(path, sets); });
}

// Every logged row of every loop, as the sink receives them (SI values, layout.width() per row).
struct LoopRows {
  explicit LoopRows(const ScenarioConfig& c) : layout(LoopLogLayout(c)), rows(c.loops.size()) {}
  void Add(std::size_t loop, LogRow row) { rows[loop].insert(rows[loop].end(), row.begin(), row.end()); }
  LogLayout layout;
  std::vector<std::vector<double>> rows;
};

// {loop name: {column: array}}: numeric columns scaled to the CSV unit, the text column as a list.
py::dict LogsAsArrays(const ScenarioConfig& c, const LoopRows& logs) {
  py::dict out;
  if (!(c.log_interval_s > 0)) return out;  // no logs, as the CLI then writes none
  const std::size_t width = logs.layout.width();
  const auto& numeric = logs.layout.numeric();
  for (std::size_t loop = 0; loop < c.loops.size(); ++loop) {
    const std::vector<double>& data = logs.rows[loop];
    const std::size_t n = width == 0 ? 0 : data.size() / width;
    py::dict columns;
    for (std::size_t col = 0; col < numeric.size(); ++col) {
      py::array_t<double> a(static_cast<py::ssize_t>(n));
      double* v = a.mutable_data();
      const double scale = numeric[col].scale;
      for (std::size_t r = 0; r < n; ++r) v[r] = data[r * width + col] * scale;  // as LoopCsvWriter::Write
      columns[py::str(numeric[col].name)] = a;
    }
    if (logs.layout.has_text()) {
      py::list text;
      const auto& values = logs.layout.text_values();
      for (std::size_t r = 0; r < n; ++r) text.append(values.at(static_cast<std::size_t>(data[r * width + numeric.size()])));
      columns[py::str(logs.layout.text_name())] = text;
    }
    out[py::str(c.loops[loop].name)] = columns;
  }
  return out;
}

// (summary.json text, logs, files written). Logs are kept when output.log_interval_s > 0, as the CLI
// then writes them; files only with an output directory.
py::tuple Run(py::handle config, const std::vector<std::string>& sets, const std::optional<std::string>& output) {
  const ScenarioConfig c = LoadScenario(config, sets);
  LoopRows logs(c);
  SampleSink keep;
  if (c.log_interval_s > 0) keep = [&logs](std::size_t loop, LogRow row) { logs.Add(loop, row); };
  RunOutputs written;
  const std::string json = WithoutGil([&] {
    const RunSummary summary = output ? RunAndWrite(c, *output, &written, false, {keep, SignalCheckingProgress()})
                                      : RunClosedLoop(c, keep, SignalCheckingProgress());
    std::ostringstream text;
    WriteSummaryJson(c, summary, text);
    return text.str();
  });
  return py::make_tuple(json, LogsAsArrays(c, logs), written.files);
}

// {column: array} of `magsim orbit`'s CSV (time_s, utc as a list of ISO-8601 strings, kOrbitColumns).
py::dict Orbit(py::handle config, const std::vector<std::string>& sets, std::optional<double> interval_s) {
  const ScenarioConfig c = LoadScenario(config, sets);
  const double step_s = OrbitSampleInterval(c, interval_s, kPythonArguments);
  std::vector<double> times;
  std::vector<std::string> utc;
  std::vector<std::array<double, kOrbitValueCount>> values;
  WithoutGil([&] {
    SampleOrbit(c, step_s, [&](double t, UtcTime u, std::span<const double, kOrbitValueCount> v) {
      times.push_back(t);
      utc.push_back(FormatUtcIso8601(u));
      std::array<double, kOrbitValueCount> row;
      std::copy(v.begin(), v.end(), row.begin());
      values.push_back(row);
    });
  });
  py::dict out;
  out["time_s"] = py::array_t<double>(static_cast<py::ssize_t>(times.size()), times.data());
  out["utc"] = py::cast(utc);
  for (std::size_t col = 0; col < kOrbitColumns.size(); ++col) {
    py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
    double* v = a.mutable_data();
    for (std::size_t r = 0; r < values.size(); ++r) v[r] = values[r][col];
    out[py::str(kOrbitColumns[col])] = a;
  }
  return out;
}

}  // namespace

void BindRun(py::module_& m) {
  m.def("_run", &Run, py::arg("config"), py::arg("sets"), py::arg("output"),
        "(summary.json text, {loop: {column: values}}, files written); see magsim.run.");
  m.def("_orbit", &Orbit, py::arg("config"), py::arg("sets"), py::arg("interval_s"),
        "{column: values} of magsim orbit's CSV; see magsim.orbit.");
  m.def(
      "_check",
      [](py::handle config, const std::vector<std::string>& sets) {
        const ScenarioConfig c = LoadScenario(config, sets);
        return WithoutGil([&] {
          std::ostringstream text;
          WriteCheckJson(c, CheckScenario(c), text);
          return text.str();
        });
      },
      py::arg("config"), py::arg("sets"), "magsim run --check's JSON text; see magsim.check.");
}

}  // namespace magsim::python
