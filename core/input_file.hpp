#pragma once
/// The one way magsim reads an input file (configurations, TLE catalogues, coefficient files, CSV
/// inputs, journals, the runs.csv and summary.json of `mc merge`): the path must name a regular file
/// (a symbolic link to one is followed), and at most a cap of bytes is read.
///
/// Why both rules: open(2) on a FIFO blocks until a writer appears, so the file is opened with
/// O_NONBLOCK (never blocks, whatever it names) and refused unless fstat says regular; and a
/// character device such as /dev/zero has no end, so reading stops at cap + 1 bytes and refuses —
/// the size is never trusted from stat alone (/proc files report 0). The checks run on the opened
/// descriptor, so a file swapped between check and read cannot slip through.
#include <cstddef>
#include <string>

namespace magsim {

/// Cap of a data input (TLE catalogue, coefficient file, `magsim field --input`, journal, runs.csv,
/// summary.json) [bytes]: 64 MiB. 100 000 three-line TLE entries take 21 MB, the largest official
/// coefficient file 0.1 MB.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

/// Cap of a YAML configuration (`run`, `mc`, `study`) [bytes]: 256 KiB, 64 times the largest
/// shipped scenario. yaml-cpp scans only about 2–4 MB/s on this project's machines (measured:
/// 1 MiB of one plain scalar took 0.26 s to check and 0.22 s to load), so the cap is what keeps
/// every configuration accepted or refused within about a tenth of a second.
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{256} << 10;

/// What tells a file's contents apart without reading them: device, inode, size, modification time.
struct FileStamp {
  unsigned long long device{0}, inode{0}, size_bytes{0};
  long long mtime_ns{0};  ///< modification time [ns since the epoch]
  bool operator==(const FileStamp&) const = default;
};

/// The stamp of `path` (links followed); false when it cannot be stat'ed.
bool StampOfFile(const std::string& path, FileStamp* stamp);

/// The whole of `path`. Throws InputError "<path>: <reason>" (the path clipped for the message)
/// when it cannot be opened (with the system's reason), is not a regular file (naming what it is:
/// a directory, a FIFO, a character device, …), is larger than `max_bytes`, or a read fails.
/// `what` names the kind of file in messages, e.g. "TLE file". `stamp`, if given, receives the
/// stamp of the descriptor read (the file actually read, not one swapped in later).
std::string ReadInputFile(const std::string& path, std::size_t max_bytes, const std::string& what,
                          FileStamp* stamp = nullptr);

/// The first `max_bytes` bytes of `path` (less for a shorter file), under the same checks except
/// the size: for peeking at a file's header line without reading all of it.
std::string ReadInputFileHead(const std::string& path, std::size_t max_bytes, const std::string& what);

/// All of an already open descriptor (standard input, a pipe), at most `max_bytes`: InputError naming
/// `name` when it holds more (a pipe that never ends, /dev/zero) or a read fails.
std::string ReadInputDescriptor(int fd, std::size_t max_bytes, const std::string& name, const std::string& what);

/// "a directory", "a FIFO", "a character device", "a block device", "a socket", "a symbolic link",
/// "a regular file" or "a special file" for a st_mode (messages about what a path is).
const char* FileTypeName(unsigned st_mode);

}  // namespace magsim
