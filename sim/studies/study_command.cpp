#include "study_command.hpp"

#include <chrono>
#include <iostream>
#include <memory>

#include <yaml-cpp/yaml.h>

#include "core/input_error.hpp"
#include "sim/studies/studies.hpp"

namespace magsim {

StudyRunResult RunStudy(const std::string& config_path, const std::vector<std::string>& set_flags,
                        const std::string& output_dir, int threads) {
  const auto start = std::chrono::steady_clock::now();
  auto source = std::make_shared<YamlSource>();
  const YAML::Node root = LoadYamlWithOverrides(config_path, set_flags, *source);
  YamlReader config(root, "", source);
  std::vector<std::string> names;
  for (const StudyEntry& e : StudyRegistry()) names.emplace_back(e.name);
  const std::string name = config.Choice("study", "", names);
  const StudyEntry* entry = nullptr;
  for (const StudyEntry& e : StudyRegistry()) {
    if (e.name == name) entry = &e;
  }

  StudyOutput output;
  JsonWriter& json = output.summary();
  json.BeginObject();
  json.String("study", name);
  json.String("reproduces", std::string(entry->reproduces));
  json.String("config_file", config_path);
  json.BeginArray("overrides");
  for (const std::string& s : set_flags) json.String("", s);
  json.EndArray();
  YAML::Emitter resolved;
  resolved << root;
  json.String("resolved_config_yaml", resolved.c_str());
  json.BeginObject("results");
  StudyRun run{config, output, json, threads};
  entry->run(run);
  json.EndObject();
  const double wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json.Number("wall_time_s", wall_time_s);
  json.BeginArray("files");
  for (const std::string& f : output.FileNames()) json.String("", f);
  json.EndArray();
  json.String("status", "ok");
  json.EndObject();
  json.End();

  StudyRunResult result{name, output_dir.empty() ? "results/" + name : output_dir, output.FileNames(), wall_time_s};
  output.Commit(result.directory);
  return result;
}

void AddStudySubcommand(CLI::App& app) {
  struct Options {
    std::string config;
    std::vector<std::string> sets;
    std::string output;
    int threads{0};
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("study", "Run a study of the papers (configs/studies/*.yaml): CSV tables + summary.json");
  cmd->add_option("config", o->config, "Study YAML file, e.g. configs/studies/inclination_sweep.yaml")->required();
  cmd->add_option("--set", o->sets, "Override a key: --set orbits=2 (repeatable; dotted keys for sections)");
  cmd->add_option("--output", o->output, "Output directory (default results/<study>/)");
  cmd->add_option("--threads", o->threads, "Threads for the studies that fly many runs (sensor_sweep; default: all cores; the files do not depend on it)")
      ->check(CLI::Range(0, 1024));
  std::string list;
  for (const StudyEntry& e : StudyRegistry()) list += "  " + std::string(e.name) + " — " + std::string(e.reproduces) + "\n";
  cmd->footer("Studies (the `study:` key of the file):\n" + list +
              "Files appear only when the whole study succeeded. docs/studies.md documents every key;\n"
              "scripts/plot_study.py DIR draws the figures and scripts/run_studies.sh regenerates all.");
  cmd->callback([o] {
    // The study computes in memory and writes only at the end: Ctrl-C ends it at once (main()
    // installs that), removing the staging directory.
    const StudyRunResult r = RunStudy(o->config, o->sets, o->output, o->threads);
    std::cout << "magsim study " << r.study << ": " << r.files.size() << " files in " << r.directory << "/ ("
              << r.wall_time_s << " s)\n";
  });
}

}  // namespace magsim
