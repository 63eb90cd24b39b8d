#pragma once
/// An output file that appears under its final name only when complete: data goes to a temporary
/// file beside the target, Commit() flushes and renames it (atomic on POSIX), and a destructor
/// without Commit() — an error or exception path — removes the temporary. A crash leaves at most a
/// `.tmp` file, never a half-written target.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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
  bool committed_{false};
};

/// Creates `directory` and its parents if needed (the target of `--output`). Throws InputError
/// naming the flag, the directory and the system's reason.
void CreateOutputDirectory(const std::string& directory);

/// CreateOutputDirectory for a command that may still fail before its first file is complete: the
/// destructor removes the directories this object created that are still empty, so a failed run
/// leaves no empty `--output` directory behind. Directories that existed before are never touched.
class OutputDirectory {
 public:
  explicit OutputDirectory(const std::string& directory);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

 private:
  std::vector<std::filesystem::path> created_;  ///< deepest first
};

}  // namespace magsim
