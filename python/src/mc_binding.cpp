#include "mc_binding.hpp"

#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "sim/montecarlo/campaign.hpp"
#include "sim/montecarlo/campaign_spec.hpp"
#include "signals.hpp"

namespace magsim::python {
namespace py = pybind11;

void BindMonteCarlo(py::module_& m) {
  m.def(
      "_mc",
      [](const std::string& path, const std::vector<std::string>& sets, std::optional<long long> runs, int threads,
         const std::string& output_dir) {
        WithoutGil([&] {
          const mc::CampaignSpec spec = mc::LoadCampaignSpec(path, sets, runs);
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
      "Runs the campaign into output_dir (runs.csv, summary.json, histogram.csv); see magsim.mc.");
}

}  // namespace magsim::python
