#include "atomic_file.hpp"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/input_error.hpp"
#include "core/input_file.hpp"
#include "sim/io/output_directory.hpp"
#include "sim/io/signal_cleanup.hpp"

namespace magsim {
namespace {

std::string Reason(int error) { return std::strerror(error); }

[[noreturn]] void Refuse(const std::string& path, const std::string& why) {
  throw InputError(ClipForMessage(path) + ": " + why);
}

// Opens a character device or a FIFO for writing without ever blocking (a FIFO without a reader is
// ENXIO at once), then makes the descriptor blocking for the writes.
int OpenDirect(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    if (error == ENXIO) Refuse(path, "is a FIFO that no process reads: nothing was written (start the reader first)");
    Refuse(path, "cannot open it for writing (" + Reason(error) + ")");
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  return fd;
}

bool WriteAll(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

AtomicOutputFile::AtomicOutputFile(std::string path) : path_(std::move(path)), target_(path_) {
  struct stat link {};
  if (::lstat(path_.c_str(), &link) == 0) {
    struct stat st = link;
    if (S_ISLNK(link.st_mode) && ::stat(path_.c_str(), &st) != 0) {
      Refuse(path_, "is a symbolic link to nothing (" + Reason(errno) +
                        "): magsim writes through a link only to an existing file or device");
    }
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
      direct_fd_ = OpenDirect(path_);
      direct_ = true;
      return;
    }
    if (!S_ISREG(st.st_mode)) {
      Refuse(path_, std::string("is ") + FileTypeName(st.st_mode) +
                        (S_ISLNK(link.st_mode) ? " (through a symbolic link)" : "") +
                        ": an output file may replace only a regular file, or write into a character device or FIFO");
    }
    if (S_ISLNK(link.st_mode)) {  // replace the file the link names, keep the link
      char resolved[PATH_MAX];
      if (::realpath(path_.c_str(), resolved) == nullptr) Refuse(path_, "cannot resolve the symbolic link (" + Reason(errno) + ")");
      target_ = resolved;
    }
  }
  temp_path_ = target_ + ".tmp." + std::to_string(::getpid());
  const std::filesystem::path target(target_);
  const std::filesystem::path parent = target.has_parent_path() ? target.parent_path() : ".";
  RemoveStaleTemporaries(parent, target.filename().string() + ".tmp.");  // left by killed writers
  cleanup_slot_ = RegisterTemporary(temp_path_, TemporaryKind::kFile);
  errno = 0;
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    // ofstream keeps no reason; errno from the failed open(2) does (e.g. "No such file or directory").
    const std::string reason = errno != 0 ? Reason(errno) : "unknown reason";
    UnregisterTemporary(cleanup_slot_);
    throw InputError(ClipForMessage(path_) + ": cannot create the output file: " + reason + " (while creating " +
                     ClipForMessage(temp_path_) + ")");
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  if (direct_) {
    if (direct_fd_ >= 0) ::close(direct_fd_);
    return;
  }
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
  }
  UnregisterTemporary(cleanup_slot_);
}

void AtomicOutputFile::Commit() {
  if (direct_) {
    const bool ok = WriteAll(direct_fd_, buffer_.str());
    const int error = errno;
    ::close(direct_fd_);
    direct_fd_ = -1;
    if (!ok) throw InputError(ClipForMessage(path_) + ": write failed (" + Reason(error) + ")");
    committed_ = true;
    return;
  }
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) throw InputError(ClipForMessage(path_) + ": write failed (disk full?)");
  std::error_code ec;
  std::filesystem::rename(temp_path_, target_, ec);
  if (ec) throw InputError(ClipForMessage(path_) + ": cannot move the finished file into place: " + ec.message());
  committed_ = true;
  UnregisterTemporary(cleanup_slot_);
  cleanup_slot_ = -1;
}

void CreateOutputDirectory(const std::string& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec || !std::filesystem::is_directory(directory)) {
    throw InputError("--output " + ClipForMessage(directory) + ": cannot create the output directory (" + ec.message() +
                     ")");
  }
}

}  // namespace magsim
