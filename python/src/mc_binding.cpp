#include "mc_binding.hpp"

#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include "sim/montecarlo/campaign.hpp"
#include "sim/montecarlo/campaign_spec.hpp"
#include "python_yaml.hpp"
#include "signals.hpp"

namespace magsim::python {
namespace py = pybind11;

namespace {

// How a dict campaign is named in messages and in summary.json's `config`, as for run().
constexpr const char* kDictDocument = "<dict>";

// A path is loaded as `magsim mc PATH` loads it; a dict as that file's content would be, its `base`
// taken from the working directory. The dict's text for the fingerprint is its YAML emission, so the
// same dict resumes the same campaign.
mc::CampaignSpec LoadSpec(py::handle spec, const std::vector<std::string>& sets, std::optional<long long> runs) {
  if (py::isinstance<py::dict>(spec)) {
    const YAML::Node root = YamlFromPython(spec, kDictDocument);
    return WithoutGil([&] {
      YAML::Emitter text;
      text << root;
      return mc::LoadCampaignSpecFromNode(root, {kDictDocument, "", text.c_str()}, sets, runs);
    });
  }
  const std::string path = spec.cast<std::string>();
  return WithoutGil([&] { return mc::LoadCampaignSpec(path, sets, runs); });
}

}  // namespace

void BindMonteCarlo(py::module_& m) {
  m.def(
      "_mc",
      [](py::handle spec_argument, const std::vector<std::string>& sets, std::optional<long long> runs, int threads,
         const std::string& output_dir) {
        const mc::CampaignSpec spec = LoadSpec(spec_argument, sets, runs);
        WithoutGil([&] {
          mc::CampaignOptions options;
          options.output_dir = output_dir;
          options.threads = threads;
          options.progress = false;
          mc::CampaignSession session(spec, options);
          mc::RunOnThreads(session, threads, CheckPythonSignals);
          session.Finish();
        });
      },
      py::arg("spec"), py::arg("sets"), py::arg("runs"), py::arg("threads"), py::arg("output_dir"),
      "Runs the campaign (a path or a dict) into output_dir (runs.csv, summary.json, histogram.csv); see magsim.mc.");
}

}  // namespace magsim::python
