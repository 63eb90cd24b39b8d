#include "interrupt.hpp"

#include <csignal>

namespace magsim {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void OnSignal(int sig) { g_signal = sig; }

}  // namespace

void InstallInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  // One-shot: the second Ctrl-C gets the default action. SA_RESTART: a write(2) of the journal or a
  // log that the signal lands in is resumed rather than failing with EINTR; the flag is polled.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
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
