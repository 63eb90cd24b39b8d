#include "progress.hpp"

#include <unistd.h>

#include <string>

namespace magsim::mc {

Progress::Progress(long long total, bool enabled)
    : total_(total), enabled_(enabled && total > 0), terminal_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_print_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::Tick() {
  ++done_;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_print_s = std::chrono::duration<double>(now - last_print_).count();
  const long long decile = done_ * 10 / total_;
  if (terminal_ ? since_print_s >= 0.1 : (decile > last_printed_decile_ || since_print_s >= 30.0)) {
    last_printed_decile_ = decile;
    last_print_ = now;
    Print(false);
  }
}

void Progress::Finish() {
  if (enabled_) Print(true);
}

void Progress::Print(bool final_line) {
  const double t_s = elapsed_s();
  const double rate = t_s > 0 ? static_cast<double>(done_) / t_s : 0.0;
  const double eta_s = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  const double fraction = static_cast<double>(done_) / static_cast<double>(total_);
  char line[160];
  if (final_line) {
    std::snprintf(line, sizeof line, "%smc: %lld runs in %.1f s (%.1f runs/s)", terminal_ ? "\r" : "", done_, t_s,
                  rate);
  } else if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
    std::snprintf(line, sizeof line, "\r[%s] %lld/%lld %5.1f%%  %.1f runs/s  ETA %.0f s ", bar.c_str(), done_,
                  total_, 100.0 * fraction, rate, eta_s);
  } else {
    std::snprintf(line, sizeof line, "mc: %lld/%lld runs (%.0f%%), %.1f runs/s, ETA %.0f s", done_, total_,
                  100.0 * fraction, rate, eta_s);
  }
  std::fputs(line, stderr);
  if (final_line && terminal_) std::fputs("\x1b[K", stderr);  // clear the rest of the bar
  if (!terminal_ || final_line) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace magsim::mc
