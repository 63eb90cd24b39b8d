#pragma once
/// Campaign progress on stderr: a redrawn bar with rate and ETA when stderr is a terminal, plain
/// lines every 10 % or 30 s otherwise (log files and CI stay readable).
#include <chrono>
#include <cstdio>

namespace magsim::mc {

class Progress {
 public:
  /// `total` runs to do in this process; `enabled` = false prints nothing.
  Progress(long long total, bool enabled);
  /// One more run finished (call under the caller's lock).
  void Tick();
  /// Final line with the wall time and throughput.
  void Finish();
  double elapsed_s() const;

 private:
  void Print(bool final_line);
  long long total_;
  long long done_{0};
  bool enabled_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_print_;
  long long last_printed_decile_{0};
};

}  // namespace magsim::mc
