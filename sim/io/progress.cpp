#include "progress.hpp"

#include <unistd.h>

namespace magsim {

Progress::Progress(std::string label, std::string unit, long long total, bool enabled, double quiet_for_s)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      enabled_(enabled && total > 0),
      terminal_(::isatty(STDERR_FILENO) == 1),
      quiet_for_s_(quiet_for_s),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::Advance(long long done) {
  done_ = done;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!started_ && std::chrono::duration<double>(now - start_).count() < quiet_for_s_) return;
  const double since_print_s = std::chrono::duration<double>(now - last_print_).count();
  const long long decile = done_ * 10 / total_;
  // After a quiet period the display starts at once (the job is known to be long by then).
  const bool first_after_quiet = !started_ && quiet_for_s_ > 0.0;
  if (first_after_quiet ||
      (terminal_ ? since_print_s >= 0.1 : (decile > last_printed_decile_ || since_print_s >= 30.0))) {
    started_ = true;
    last_printed_decile_ = decile;
    last_print_ = now;
    Print(false);
  }
}

void Progress::Finish(bool always, long long done) {
  if (done >= 0) done_ = done;
  if (enabled_ && (always || started_)) Print(true);
}

void Progress::Print(bool final_line) {
  const double t_s = elapsed_s();
  const double rate = t_s > 0 ? static_cast<double>(done_) / t_s : 0.0;
  const double eta_s = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  const double fraction = static_cast<double>(done_) / static_cast<double>(total_);
  const char* unit = unit_.c_str();
  // Runs come at tens per second, steps at millions: no decimals once they say nothing.
  const int rate_decimals = rate >= 100.0 ? 0 : 1;
  char line[200];
  if (final_line) {
    std::snprintf(line, sizeof line, "%s%s: %lld %s in %.1f s (%.*f %s/s)", terminal_ ? "\r" : "", label_.c_str(),
                  done_, unit, t_s, rate_decimals, rate, unit);
  } else if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
    std::snprintf(line, sizeof line, "\r[%s] %lld/%lld %5.1f%%  %.*f %s/s  ETA %.0f s ", bar.c_str(), done_, total_,
                  100.0 * fraction, rate_decimals, rate, unit, eta_s);
  } else {
    std::snprintf(line, sizeof line, "%s: %lld/%lld %s (%.0f%%), %.*f %s/s, ETA %.0f s", label_.c_str(), done_,
                  total_, unit, 100.0 * fraction, rate_decimals, rate, unit, eta_s);
  }
  std::fputs(line, stderr);
  if (final_line && terminal_) std::fputs("\x1b[K", stderr);  // clear the rest of the bar
  if (!terminal_ || final_line) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace magsim
