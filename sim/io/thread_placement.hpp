#pragma once
/// Nudges for where a helper thread runs. Both are hints: on systems without the Linux calls they
/// do nothing, and results never depend on them.
namespace magsim {

/// The CPU the calling thread is running on, or −1 when unknown.
int CurrentCpu();

/// Moves the calling thread once to a CPU other than `cpu` (when the process may use one), then
/// gives the scheduler back its free choice: the thread stays where it was moved unless the
/// scheduler later has a reason to move it.
void MoveOffCpu(int cpu);

}  // namespace magsim
