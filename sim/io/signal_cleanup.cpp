#include "signal_cleanup.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>

namespace magsim {
namespace {

// A slot is free, being filled by its owner, or ready (the handler may act on it only then).
enum SlotState : int { kFree = 0, kFilling = 1, kReady = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  TemporaryKind kind{TemporaryKind::kFile};
  char path[PATH_MAX]{};
};
static_assert(std::atomic<int>::is_always_lock_free);

// 64 slots: a run has at most a staging directory plus a few files open at once per thread, and a
// campaign with --log-runs one such set per worker thread.
std::array<Slot, 64> g_slots;

// Removes the entries of `dir` (not recursive: rmdir fails on a subdirectory, which is left for
// the stale sweep) and then `dir` itself. getdents64 instead of readdir: readdir may allocate.
void RemoveFlatDirectory(const char* dir) {
  const int fd = ::open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    alignas(8) char buffer[4096];
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
      if (n <= 0) break;
      for (long offset = 0; offset < n;) {
        // struct linux_dirent64: d_ino (8), d_off (8), d_reclen (2), d_type (1), d_name.
        unsigned short reclen = 0;
        std::memcpy(&reclen, buffer + offset + 16, sizeof reclen);
        const char* name = buffer + offset + 19;
        if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0) ::unlinkat(fd, name, 0);
        offset += reclen;
      }
    }
    ::close(fd);
  }
  ::rmdir(dir);
}

}  // namespace

int RegisterTemporary(const std::string& path, TemporaryKind kind) {
  if (path.size() >= PATH_MAX) return -1;
  for (std::size_t i = 0; i < g_slots.size(); ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    g_slots[i].kind = kind;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(kReady);
    return static_cast<int>(i);
  }
  return -1;
}

void UnregisterTemporary(int slot) {
  if (slot < 0 || slot >= static_cast<int>(g_slots.size())) return;
  g_slots[static_cast<std::size_t>(slot)].state.store(kFree);
}

void RemoveRegisteredTemporaries() {
  // Files first: a registered file may live in a registered staging directory.
  for (TemporaryKind pass : {TemporaryKind::kFile, TemporaryKind::kFlatDirectory}) {
    for (Slot& s : g_slots) {
      if (s.state.load() != kReady || s.kind != pass) continue;
      if (pass == TemporaryKind::kFile) {
        ::unlink(s.path);
      } else {
        RemoveFlatDirectory(s.path);
      }
    }
  }
}

}  // namespace magsim
