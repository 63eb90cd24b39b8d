#include "output_directory.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/input_error.hpp"
#include "core/input_file.hpp"
#include "sim/io/signal_cleanup.hpp"

namespace magsim {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kTmpMarker = ".tmp.";

// `.<leaf>.<middle>.tmp.<pid>`: hidden, beside the target, in the temporary pattern. (Appends, not
// operator+ on a literal: GCC 12 warns falsely about the latter, -Wrestrict.)
std::string HiddenTemporaryName(const std::string& leaf, const std::string& middle) {
  std::string name(".");
  name += leaf;
  name += '.';
  name += middle;
  name += kTmpMarker;
  name += std::to_string(::getpid());
  return name;
}

bool ProcessIsAlive(long pid) {
  if (pid <= 0) return true;  // 0 and negatives name process groups: never treat as dead
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;  // EPERM: alive, another user's
}

std::string SystemReason(int error) { return std::strerror(error); }

// Carries the old directory's entry `from` into the staging directory as `to`, keeping what it is:
// the entry itself is hard-linked (link(2) never follows a symbolic link), so a link stays the same
// link, dangling or not, and a FIFO or a device node the same node; a directory is made anew and
// its entries carried one by one. Where a hard link is refused (a filesystem without them, another
// user's file under protected_hardlinks), a regular file is copied, a link or a FIFO made again as
// it was; anything else refuses the run, naming the entry. Throws InputError.
void CarryOver(const fs::path& from, const fs::path& to, const std::string& shown) {
  struct stat st {};
  if (::lstat(from.c_str(), &st) != 0) return;  // gone meanwhile: nothing to keep
  const auto refuse = [&](const std::string& why) {
    throw InputError(ClipForMessage(shown) + ": " + why + "; nothing was replaced (move it out of the directory to "
                     "write the new output there)");
  };
  if (S_ISDIR(st.st_mode)) {
    if (::mkdir(to.c_str(), st.st_mode & 07777) != 0) refuse("cannot make this directory again in the new output (" + SystemReason(errno) + ")");
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(from, ec)) {
      const std::string name = entry.path().filename().string();
      CarryOver(entry.path(), to / name, shown + "/" + name);
    }
    if (ec) refuse("cannot list this directory (" + ec.message() + ")");
    return;
  }
  if (::linkat(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), 0) == 0) return;
  const int link_error = errno;
  std::error_code ec;
  if (S_ISREG(st.st_mode)) {
    fs::copy_file(from, to, ec);
    if (!ec) return;
    refuse("cannot carry this file of the previous run over into the new output (" + ec.message() + ")");
  }
  if (S_ISLNK(st.st_mode)) {
    const fs::path target = fs::read_symlink(from, ec);
    if (!ec) fs::create_symlink(target, to, ec);
    if (!ec) return;
    refuse("cannot make this symbolic link again in the new output (" + ec.message() + ")");
  }
  if (S_ISFIFO(st.st_mode) && ::mkfifo(to.c_str(), st.st_mode & 07777) == 0) return;
  refuse(std::string("is ") + FileTypeName(st.st_mode) + ", which cannot be kept in the new output (a hard link " +
         "to it was refused: " + SystemReason(link_error) + ")");
}

}  // namespace

bool ParseTemporaryName(const std::string& name, long* pid) {
  const std::size_t at = name.rfind(kTmpMarker);
  if (at == std::string::npos || at == 0) return false;
  const std::string digits = name.substr(at + kTmpMarker.size());
  if (digits.empty() || digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) return false;
  *pid = std::stol(digits);
  return true;
}

std::vector<std::string> RemoveStaleTemporaries(const fs::path& directory, const std::string& name_prefix) {
  std::vector<std::string> removed;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(directory, ec)) {
    const std::string name = entry.path().filename().string();
    long pid = 0;
    if (name.compare(0, name_prefix.size(), name_prefix) != 0 || !ParseTemporaryName(name, &pid)) continue;
    if (pid == static_cast<long>(::getpid()) || ProcessIsAlive(pid)) continue;
    std::error_code remove_ec;
    fs::remove_all(entry.path(), remove_ec);
    if (!remove_ec) removed.push_back(entry.path().string());
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

fs::path ReplaceDirectory(const fs::path& staged, const fs::path& target, const fs::path& aside, SwapMethod method,
                          const std::function<void()>& after_each_rename) {
  const auto step_done = [&] {
    if (after_each_rename) after_each_rename();
  };
  const auto fail = [&](const std::string& what, int error) {
    throw InputError(ClipForMessage(target.string()) + ": cannot put the new output directory in place (" + what + ": " +
                     SystemReason(error) + ")");
  };
  std::error_code ec;
  if (!fs::exists(target, ec)) {
    if (::rename(staged.c_str(), target.c_str()) == 0) {
      step_done();
      return {};
    }
    if (errno != EEXIST && errno != ENOTEMPTY) fail("rename", errno);
    // Another writer created the target meanwhile: replace it like any old directory.
  }
  if (method == SwapMethod::kExchange) {
    if (::renameat2(AT_FDCWD, staged.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
      step_done();
      return staged;
    }
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) fail("renameat2 RENAME_EXCHANGE", errno);
  }
  if (::rename(target.c_str(), aside.c_str()) != 0) fail("rename aside", errno);
  step_done();  // a kill here leaves no target; the old directory survives at `aside`
  if (::rename(staged.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::rename(aside.c_str(), target.c_str());  // put the old one back
    fail("rename", error);
  }
  step_done();
  return aside;
}

StagedOutputDirectory::StagedOutputDirectory(const std::string& target, const std::string& flag) {
  fs::path t = fs::path(target).lexically_normal();
  if (!t.has_filename()) t = t.parent_path();  // "out/" names the same directory as "out"
  std::error_code ec;
  if (fs::is_symlink(t, ec)) t = fs::canonical(t, ec);  // replace the directory, keep the link
  if (t.empty() || t == t.root_path() || t.filename() == "." || t.filename() == "..") {
    throw InputError(flag + " " + ClipForMessage(target) + ": name a directory to create or replace (not a root, . or ..)");
  }
  if (fs::exists(t, ec) && !fs::is_directory(t, ec)) {
    throw InputError(flag + " " + ClipForMessage(target) + ": exists and is not a directory");
  }
  target_ = t.string();
  const fs::path parent = t.has_parent_path() ? t.parent_path() : fs::path(".");
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_parents_.push_back(p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(parent, ec);
  if (!fs::is_directory(parent)) {
    throw InputError(flag + " " + ClipForMessage(target) + ": cannot create the parent directory " + ClipForMessage(parent.string()) + " (" +
                     ec.message() + ")");
  }
  const std::string leaf = t.filename().string();
  std::string own_prefix(".");
  own_prefix += leaf;
  own_prefix += '.';
  RemoveStaleTemporaries(parent, own_prefix);  // staging directories of killed runs
  RemoveStaleTemporaries(t);                          // files of killed runs of earlier versions, or of `mc`
  static std::atomic<int> counter{0};
  for (int attempt = 0; attempt < 100 && staging_.empty(); ++attempt) {
    const fs::path staging = parent / HiddenTemporaryName(leaf, std::to_string(counter++));
    if (fs::create_directory(staging, ec)) staging_ = staging.string();
  }
  if (staging_.empty()) {
    throw InputError(flag + " " + ClipForMessage(target) + ": cannot create a staging directory beside it (" + ec.message() + ")");
  }
  cleanup_slot_ = RegisterTemporary(staging_, TemporaryKind::kFlatDirectory);
}

StagedOutputDirectory::~StagedOutputDirectory() {
  std::error_code ec;
  fs::remove_all(staging_, ec);  // the abandoned new run, or (after Commit) the old directory
  UnregisterTemporary(cleanup_slot_);
  if (committed_) return;
  for (const fs::path& p : created_parents_) {
    if (!fs::remove(p, ec)) break;  // only an empty directory goes; a non-empty one ends the walk up
  }
}

void StagedOutputDirectory::RefuseForeignEntries(const std::vector<std::string>& names) const {
  for (const std::string& name : names) {
    struct stat st {};
    const fs::path old = fs::path(target_) / name;
    if (::lstat(old.c_str(), &st) != 0 || S_ISREG(st.st_mode)) continue;  // absent, or a file it replaces
    throw InputError(ClipForMessage(old.string()) + ": is " + FileTypeName(st.st_mode) +
                     ", not a file of an earlier run: this run writes a file of that name and would replace it " +
                     "(move it away or choose another output directory)");
  }
}

std::vector<std::string> StagedOutputDirectory::Commit() {
  std::vector<std::string> carried;
  std::error_code ec;
  if (fs::is_directory(target_, ec)) {
    std::vector<std::string> written;
    for (const auto& entry : fs::directory_iterator(staging_, ec)) written.push_back(entry.path().filename().string());
    RefuseForeignEntries(written);
    for (const auto& entry : fs::directory_iterator(target_, ec)) {
      const std::string name = entry.path().filename().string();
      long pid = 0;
      const fs::path dest = fs::path(staging_) / name;
      if (ParseTemporaryName(name, &pid) || fs::exists(fs::symlink_status(dest))) continue;
      CarryOver(entry.path(), dest, target_ + "/" + name);  // hard links: nothing copied, nothing followed
      carried.push_back(name);
    }
  }
  std::sort(carried.begin(), carried.end());
  const fs::path t(target_);
  // The fallback's parking place keeps the temporary pattern, so a sweep finds it after a kill.
  const fs::path aside = t.parent_path() / HiddenTemporaryName(t.filename().string(), "old");
  const fs::path old = ReplaceDirectory(staging_, target_, aside, SwapMethod::kExchange);
  committed_ = true;
  fs::remove_all(old, ec);  // the previous run (at staging_ after an exchange); a no-op for a new target
  return carried;
}

}  // namespace magsim
