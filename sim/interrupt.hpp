#pragma once
/// Ctrl-C (SIGINT) and SIGTERM as a request to stop cleanly: long jobs poll InterruptRequested()
/// at safe points and throw Interrupted, so destructors remove temporary files and the directories
/// a run created, and a campaign journals the runs it finished. A second signal more than half a
/// second after the first kills at once (a repeat within that time is the same request delivered
/// twice). Killing is still safe: outputs only ever appear complete.
#include <stdexcept>
#include <string>

namespace magsim {

class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs the handlers for SIGINT and SIGTERM. Only `magsim run` and `magsim mc` do:
/// the other commands are short, and Ctrl-C should end them (or a `field` reading stdin) at once.
void InstallInterruptHandlers();
/// True once a handled signal has arrived.
bool InterruptRequested();
/// The signal that arrived (0 if none); the exit status is 128 + it, as for a shell.
int InterruptSignal();
/// Throws Interrupted("interrupted by <SIGNAL>: <what>") if a signal has arrived.
void ThrowIfInterrupted(const std::string& what);

}  // namespace magsim
