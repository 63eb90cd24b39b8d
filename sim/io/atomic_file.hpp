#pragma once
/// An output file that appears under its final name only when complete: data goes to a temporary
/// file beside the target, Commit() flushes and renames it (atomic on POSIX), and a destructor
/// without Commit() — an error or exception path — removes the temporary. The temporary
/// `<path>.tmp.<pid>` is registered with sim/io/signal_cleanup.hpp, so a fatal SIGINT/SIGTERM removes
/// it too; after kill -9 it is left until the next writer of the same file removes it (the
/// constructor sweeps `<path>.tmp.<pid>` of dead processes, sim/io/output_directory.hpp). Never a
/// half-written target.
#include <filesystem>
#include <fstream>
#include <string>

namespace magsim {

class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out_; }
  /// Throws InputError if the data could not be written or renamed.
  void Commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream out_;
  int cleanup_slot_{-1};
  bool committed_{false};
};

/// Creates `directory` and its parents if needed (the target of `--output`). Throws InputError
/// naming the flag, the directory and the system's reason.
void CreateOutputDirectory(const std::string& directory);

}  // namespace magsim
