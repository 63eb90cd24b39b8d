#pragma once
/// An output file that appears under its final name only when complete: data goes to a temporary
/// file beside the target, Commit() flushes and renames it (atomic on POSIX), and a destructor
/// without Commit() — an error or exception path — removes the temporary. The temporary
/// `<path>.tmp.<pid>` is registered with sim/io/signal_cleanup.hpp, so a fatal SIGINT/SIGTERM removes
/// it too; after kill -9 it is left until the next writer of the same file removes it (the
/// constructor sweeps `<path>.tmp.<pid>` of dead processes, sim/io/output_directory.hpp). Never a
/// half-written target.
///
/// What the path may be. magsim never deletes or replaces anything but a regular file:
///   - nothing yet, or a regular file: replaced as above;
///   - a symbolic link to a regular file: that file is replaced (in its own directory); the link
///     stays;
///   - a character device or a FIFO, or a link to one (/dev/null, /dev/stdout, /proc/self/fd/1, a
///     named pipe): written directly, as `tee` does, never replaced. The data is kept in memory and
///     written whole at Commit(), so the device gets nothing unless the command succeeded. A FIFO
///     must already have a reader when the file is opened: magsim never waits for one;
///   - anything else (a directory, a block device, a socket, a dangling link): refused, InputError.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace magsim {

class AtomicOutputFile {
 public:
  /// Throws InputError naming `path` when it may not be written (see above), or the temporary cannot
  /// be created.
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return direct_ ? static_cast<std::ostream&>(buffer_) : out_; }
  /// Throws InputError if the data could not be written or renamed.
  void Commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;       ///< as given (messages)
  std::string target_;     ///< the regular file replaced (path_, or what its link names)
  std::string temp_path_;
  std::ofstream out_;
  bool direct_{false};         ///< a device or FIFO, written directly
  int direct_fd_{-1};          ///< its descriptor until Commit()
  std::ostringstream buffer_;  ///< its data until Commit()
  int cleanup_slot_{-1};
  bool committed_{false};
};

/// Creates `directory` and its parents if needed (the target of `--output`). Throws InputError
/// naming the flag, the directory and the system's reason.
void CreateOutputDirectory(const std::string& directory);

}  // namespace magsim
