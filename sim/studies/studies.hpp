#pragma once
/// The studies of `magsim study`: one function per study, each in its own file, and the
/// registry that maps a configuration's `study:` name to it. A study reads its keys from `config`
/// (rejecting unknown ones) before computing anything, fills CSV tables in `output` and writes its
/// figures of merit into the open `results` object of summary.json.
#include <span>
#include <string_view>

#include "sim/io/json_writer.hpp"
#include "sim/studies/study_output.hpp"
#include "sim/io/yaml_reader.hpp"

namespace magsim {

struct StudyRun {
  YamlReader& config;   ///< the document root (`study` already read)
  StudyOutput& output;
  JsonWriter& results;  ///< inside the "results" object
  int threads{0};       ///< `--threads` for studies that fly independent runs (0: all cores); results never depend on it
};

void RunTable2Verification(StudyRun& run);   // paper Table 2
void RunModelsAlongOrbit(StudyRun& run);     // paper Figs. 2, 3, 5
void RunInclinationSweep(StudyRun& run);     // paper Fig. 7, Table 3
void RunAltitudeSweep(StudyRun& run);        // paper Figs. 8-9
void RunAltitudeInclination(StudyRun& run);  // paper Figs. 10-12
void RunLinearVsNonlinear(StudyRun& run);    // paper Figs. 13-14, Table 4
void RunManeuver(StudyRun& run);             // paper Figs. 15-16
void RunTruncation(StudyRun& run);           // Filipski & Varatharajoo, Figs. 3-8
void RunDegreeCost(StudyRun& run);           // accuracy vs evaluation time, degrees 1-13
void RunDetumbleGain(StudyRun& run);         // B-dot detumble time vs gain
void RunSensorSweep(StudyRun& run);          // model or magnetometer: one sensor error at a time
void RunDegreePenalty(StudyRun& run);        // closed-loop effort penalty vs on-board degree
void RunDeterminationVsModel(StudyRun& run); // determination and pointing error vs on-board degree

struct StudyEntry {
  std::string_view name;      ///< the `study:` value and the configs/studies/<name>.yaml stem
  std::string_view reproduces;
  void (*run)(StudyRun&);
};

std::span<const StudyEntry> StudyRegistry();

}  // namespace magsim
