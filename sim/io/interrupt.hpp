#pragma once
/// Ctrl-C (SIGINT) and SIGTERM, honoured within a second in every phase of every command (parse,
/// set-up, run, write) with exit status 130 / 143 and no partial output. Two behaviours:
/// - remove temporaries and die (the default, installed by main() before anything is parsed): the
///   handler removes the registered temporaries (sim/io/signal_cleanup.hpp: `.tmp.<pid>` files and
///   staging directories) and dies by the signal, so the shell reports 128 + the signal. Nothing is
///   polled, so a command blocked in a read, a parse of a large file or the set-up of a long
///   catalogue ends at once.
/// - stop at safe points, while a SafePointPhase exists (the simulation loop of `run`, the runs of
///   `mc`): a first signal only sets a flag; the loops poll InterruptRequested() (a closed-loop run
///   every kProgressIntervalSteps steps, milliseconds apart) and throw Interrupted, so destructors
///   remove the staging directory and a campaign journals the runs it finished. A second signal more
///   than half a second after the first kills at once (a repeat within that time is the same
///   request delivered twice, as `timeout` does by signalling the child and its group).
/// Outputs only ever appear complete either way.
#include <stdexcept>
#include <string>

namespace magsim {

class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class InterruptMode { kStopAtSafePoints, kRemoveTemporariesAndDie };

/// Installs the handlers for SIGINT and SIGTERM and sets the behaviour outside SafePointPhases.
/// main() installs kRemoveTemporariesAndDie first thing; kStopAtSafePoints makes every phase a safe
/// point phase (tests that raise a signal in their own process use it).
void InstallInterruptHandlers(InterruptMode mode = InterruptMode::kStopAtSafePoints);

/// While one exists (any thread), a signal stops at the next safe point instead of killing. Phases
/// nest; when the last one ends, a signal kills at once again — call ThrowIfInterrupted() right
/// after a phase for a signal that arrived after its last poll.
class SafePointPhase {
 public:
  SafePointPhase();
  ~SafePointPhase();
  SafePointPhase(const SafePointPhase&) = delete;
  SafePointPhase& operator=(const SafePointPhase&) = delete;
};

/// True once a handled signal has arrived.
bool InterruptRequested();
/// The signal that arrived (0 if none); the exit status is 128 + it, as for a shell.
int InterruptSignal();
/// Throws Interrupted("interrupted by <SIGNAL>: <what>") if a signal has arrived.
void ThrowIfInterrupted(const std::string& what);

}  // namespace magsim
