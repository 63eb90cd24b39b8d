#pragma once
/// Ctrl-C (SIGINT) and SIGTERM in the commands that write files. Two modes:
/// - kStopAtSafePoints (`run`, `mc`): a request to stop cleanly. Long jobs poll InterruptRequested()
///   at safe points and throw Interrupted, so destructors remove the staging directory and
///   temporary files, and a campaign journals the runs it finished. A second signal more than half
///   a second after the first kills at once (a repeat within that time is the same request
///   delivered twice).
/// - kRemoveTemporariesAndDie (`field --output`, `study`, `mc merge`): short commands that may block
///   on their input; the first signal kills at once.
/// Whenever a signal kills, the handler first removes the registered temporaries
/// (sim/io/signal_cleanup.hpp) and then dies by the signal, so the shell reports 130 (SIGINT) or 143
/// (SIGTERM) and no partial output is left. Outputs only ever appear complete either way.
#include <stdexcept>
#include <string>

namespace magsim {

class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class InterruptMode { kStopAtSafePoints, kRemoveTemporariesAndDie };

/// Installs the handlers for SIGINT and SIGTERM; every command that writes files calls it.
void InstallInterruptHandlers(InterruptMode mode = InterruptMode::kStopAtSafePoints);
/// True once a handled signal has arrived.
bool InterruptRequested();
/// The signal that arrived (0 if none); the exit status is 128 + it, as for a shell.
int InterruptSignal();
/// Throws Interrupted("interrupted by <SIGNAL>: <what>") if a signal has arrived.
void ThrowIfInterrupted(const std::string& what);

}  // namespace magsim
