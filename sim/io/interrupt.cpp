#include "interrupt.hpp"

#include <atomic>
#include <csignal>
#include <ctime>

#include "sim/io/signal_cleanup.hpp"

namespace magsim {
namespace {

// Lock-free atomics: usable in the handler and visible to every thread.
std::atomic<int> g_signal{0};
std::atomic<int> g_safe_phases{0};      // SafePointPhases alive
std::atomic<bool> g_always_safe{false};  // InstallInterruptHandlers(kStopAtSafePoints)
std::atomic<long long> g_first_signal_ms{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<long long>::is_always_lock_free &&
              std::atomic<bool>::is_always_lock_free);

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
  int none = 0;
  const bool first = g_signal.compare_exchange_strong(none, sig);
  if (first) g_first_signal_ms = now_ms;
  if (!g_always_safe && g_safe_phases.load() == 0) DieBySignal(sig);  // no safe point will see it
  if (!first && now_ms - g_first_signal_ms >= kRepeatIsNewRequest_ms) DieBySignal(sig);  // the user insists
}

}  // namespace

void InstallInterruptHandlers(InterruptMode mode) {
  g_always_safe = mode == InterruptMode::kStopAtSafePoints;
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a write(2) of the journal or a log that the signal lands in is resumed rather than
  // failing with EINTR; the flag is polled.
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

SafePointPhase::SafePointPhase() { ++g_safe_phases; }
SafePointPhase::~SafePointPhase() { --g_safe_phases; }

bool InterruptRequested() { return g_signal != 0; }

int InterruptSignal() { return g_signal; }

void ThrowIfInterrupted(const std::string& what) {
  if (!InterruptRequested()) return;
  throw Interrupted(std::string("interrupted by ") + (g_signal == SIGINT ? "SIGINT" : "SIGTERM") + ": " + what);
}

}  // namespace magsim
