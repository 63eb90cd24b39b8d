#pragma once
/// An output directory that replaces its predecessor as a whole. The new run's files are written
/// into a staging directory beside the target (`<parent>/.<name>.<n>.tmp.<pid>`); Commit() carries
/// over, by hard links, the entries of the old directory that the new run did not write, and then
/// swaps the two directories with one renameat2(RENAME_EXCHANGE) and removes the old one. At every
/// instant the target is wholly the old directory or wholly the new one, never a mix, whatever
/// kills the process (kill -9 included). Where the filesystem lacks RENAME_EXCHANGE, the old
/// directory is renamed aside first; a kill between the two renames then leaves no target at all
/// (the old directory survives under its `.tmp.<pid>` name until the next run's sweep) — still
/// never a mixed one.
///
/// Temporaries of processes that died (kill -9, power loss) are removed by the next writer of the
/// same output: RemoveStaleTemporaries. Only names of magsim's own pattern `<name>.tmp.<pid>` whose
/// pid is no live process are touched. (A pid is only meaningful on its host: two hosts writing the
/// same directory over NFS would already overwrite each other's outputs.)
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace magsim {

/// True when `file_name` has magsim's temporary pattern `<something>.tmp.<decimal pid>`; sets *pid.
bool ParseTemporaryName(const std::string& file_name, long* pid);

/// Removes (recursively) the entries of `directory` whose names start with `name_prefix` and have
/// the temporary pattern of a process that is not alive (never this process). Returns their paths,
/// sorted. A missing directory or an entry that cannot be removed is skipped silently: the sweep is
/// housekeeping and must never fail a run.
std::vector<std::string> RemoveStaleTemporaries(const std::filesystem::path& directory,
                                                const std::string& name_prefix = "");

/// How ReplaceDirectory swaps: one atomic exchange, or (filesystems without RENAME_EXCHANGE) the old
/// directory renamed aside and the new one renamed into place.
enum class SwapMethod { kExchange, kRenameAside };

/// Puts the directory `staged` at `target`. If `target` exists, the old directory ends up at
/// `staged` (kExchange) or at `aside` (kRenameAside, or kExchange on a filesystem that refuses it)
/// and its new path is returned; otherwise the result is empty. `after_each_rename` (tests) runs
/// after every rename(2), so a test can stop the sequence where a kill could. Throws InputError.
std::filesystem::path ReplaceDirectory(const std::filesystem::path& staged, const std::filesystem::path& target,
                                       const std::filesystem::path& aside, SwapMethod method,
                                       const std::function<void()>& after_each_rename = {});

class StagedOutputDirectory {
 public:
  /// Creates the parents of `target` if needed, sweeps stale temporaries of this output (in the
  /// parent and in the old target), and creates the staging directory. Throws InputError naming
  /// `flag` and the directory.
  explicit StagedOutputDirectory(const std::string& target, const std::string& flag = "--output");
  /// Without Commit(): removes the staging directory and the parents this object created if empty.
  ~StagedOutputDirectory();
  StagedOutputDirectory(const StagedOutputDirectory&) = delete;
  StagedOutputDirectory& operator=(const StagedOutputDirectory&) = delete;

  /// Where the files go until Commit().
  const std::string& path() const { return staging_; }
  const std::string& target() const { return target_; }
  /// Throws InputError when the old directory holds one of `names` as anything but a regular file
  /// (a link, a FIFO, a directory, …): the new output would replace what the user put there. Commit()
  /// checks the names written; a writer may call this before its work, to refuse early.
  void RefuseForeignEntries(const std::vector<std::string>& names) const;
  /// Carries over the old directory's other entries (hard links of the entries themselves: a user's
  /// symbolic link, dangling or to a directory, a FIFO or a device node is kept as it is, never
  /// followed or copied), swaps, removes the old directory. Returns the names of the entries carried
  /// over, sorted. Throws InputError (the target is then unchanged).
  std::vector<std::string> Commit();

 private:
  std::string target_;
  std::string staging_;
  std::vector<std::filesystem::path> created_parents_;  ///< deepest first
  int cleanup_slot_{-1};                                ///< sim/io/signal_cleanup.hpp
  bool committed_{false};
};

}  // namespace magsim
