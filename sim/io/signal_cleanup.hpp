#pragma once
/// Temporaries that a fatal signal removes before the process dies: the `.tmp.<pid>` file of every
/// AtomicOutputFile and the staging directory of every StagedOutputDirectory register here while
/// they exist. RemoveRegisteredTemporaries() is async-signal-safe (unlink, open, getdents64,
/// unlinkat, rmdir and close only; no allocation, no locks), so the SIGINT/SIGTERM handler of
/// sim/io/interrupt.hpp calls it when it lets the signal kill the process.
///
/// A staging directory is removed one level deep (its files, then itself); anything deeper is left
/// for RemoveStaleTemporaries (sim/io/output_directory.hpp) of a later run. Registration never throws
/// and never fails loudly: when all slots are taken, the temporary is just not registered, and the
/// later run's stale-temporary sweep is the fallback.
#include <string>

namespace magsim {

enum class TemporaryKind { kFile, kFlatDirectory };

/// Returns a slot number for UnregisterTemporary, or −1 if none was free or the path is too long.
int RegisterTemporary(const std::string& path, TemporaryKind kind);
/// Forgets the slot (the temporary was renamed into place or removed by its owner). −1 is a no-op.
void UnregisterTemporary(int slot);
/// Removes every registered temporary. Async-signal-safe; for the signal handler and for tests.
void RemoveRegisteredTemporaries();

}  // namespace magsim
