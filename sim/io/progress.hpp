#pragma once
/// Progress of a long job on stderr: a redrawn bar with rate and ETA when stderr is a terminal,
/// plain lines every 10 % or 30 s otherwise (log files and CI stay readable). Used by `magsim mc`
/// (runs) and `magsim run` (steps).
#include <chrono>
#include <cstdio>
#include <string>

namespace magsim {

class Progress {
 public:
  /// `total` items (`unit`, e.g. "runs") to do in this process; `enabled` = false prints nothing.
  /// `label` starts the plain and final lines ("mc"). Nothing is printed before `quiet_for_s` of
  /// wall time have passed, so short jobs stay silent.
  Progress(std::string label, std::string unit, long long total, bool enabled, double quiet_for_s = 0.0);
  /// One more item finished (call under the caller's lock).
  void Tick() { Advance(done_ + 1); }
  /// `done` items finished in all.
  void Advance(long long done);
  /// Final line with the wall time and throughput. With `always` false it is printed only if the
  /// display has started; `done` ≥ 0 sets the final count first.
  void Finish(bool always = true, long long done = -1);
  double elapsed_s() const;

 private:
  void Print(bool final_line);
  std::string label_, unit_;
  long long total_;
  long long done_{0};
  bool enabled_;
  bool terminal_;
  double quiet_for_s_;
  bool started_{false};
  std::chrono::steady_clock::time_point start_, last_print_;
  long long last_printed_decile_{0};
};

}  // namespace magsim
