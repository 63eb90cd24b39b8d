#pragma once
/// `magsim study CONFIG.yaml [--output DIR] [--set KEY=VALUE]`: runs one study configuration
/// (configs/studies/*.yaml, docs/studies.md) and writes its CSV tables and summary.json.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace magsim {

struct StudyRunResult {
  std::string study;                ///< the `study:` name
  std::string directory;            ///< where the files were written
  std::vector<std::string> files;   ///< file names inside `directory`
  double wall_time_s{0.0};
};

/// Loads the configuration (overrides applied), runs the study and commits its files to
/// `output_dir` (empty: results/<study>/). `threads` (0: all cores) is used by the studies that fly
/// independent runs (sensor_sweep); their files do not depend on it. Throws InputError on bad input;
/// then nothing is written.
StudyRunResult RunStudy(const std::string& config_path, const std::vector<std::string>& set_flags,
                        const std::string& output_dir, int threads = 0);

void AddStudySubcommand(CLI::App& app);

}  // namespace magsim
