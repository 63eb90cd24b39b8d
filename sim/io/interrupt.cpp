#include "interrupt.hpp"

#include <atomic>
#include <csignal>
#include <ctime>

#include "sim/io/signal_cleanup.hpp"

namespace magsim {
namespace {

volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_die_at_once = 0;
std::atomic<long long> g_first_signal_ms{0};  // lock-free, hence usable in a handler
static_assert(std::atomic<long long>::is_always_lock_free);

// A repeat within this time is the same request delivered twice: `timeout`, for one, signals both
// the child and its process group.
constexpr long long kRepeatIsNewRequest_ms = 500;

long long MonotonicMs() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
  return static_cast<long long>(now.tv_sec) * 1000 + now.tv_nsec / 1000000;
}

// Removes what a killed process would leave half-written, then dies by `sig` (status 128 + sig).
void DieBySignal(int sig) {
  RemoveRegisteredTemporaries();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

extern "C" void OnSignal(int sig) {
  const long long now_ms = MonotonicMs();
  if (g_signal == 0) {
    g_first_signal_ms = now_ms;
    g_signal = sig;
    if (g_die_at_once) DieBySignal(sig);
    return;
  }
  if (now_ms - g_first_signal_ms >= kRepeatIsNewRequest_ms) DieBySignal(sig);  // the user insists
}

}  // namespace

void InstallInterruptHandlers(InterruptMode mode) {
  g_die_at_once = mode == InterruptMode::kRemoveTemporariesAndDie;
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a write(2) of the journal or a log that the signal lands in is resumed rather than
  // failing with EINTR; the flag is polled.
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool InterruptRequested() { return g_signal != 0; }

int InterruptSignal() { return g_signal; }

void ThrowIfInterrupted(const std::string& what) {
  if (!InterruptRequested()) return;
  throw Interrupted(std::string("interrupted by ") + (g_signal == SIGINT ? "SIGINT" : "SIGTERM") + ": " + what);
}

}  // namespace magsim
