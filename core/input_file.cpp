#include "input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "input_error.hpp"

namespace magsim {
namespace {

// "64 MiB", "256 KiB" for whole units, else the byte count.
std::string SizeText(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 30) && bytes % (std::size_t{1} << 30) == 0) return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (std::size_t{1} << 10) && bytes % (std::size_t{1} << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

// Closes the descriptor on every path out of the reader.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

FileStamp StampOf(const struct stat& st) {
  FileStamp s;
  s.device = static_cast<unsigned long long>(st.st_dev);
  s.inode = static_cast<unsigned long long>(st.st_ino);
  s.size_bytes = static_cast<unsigned long long>(st.st_size);
  s.mtime_ns = static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
  return s;
}

// Opens `path` without blocking and checks that it is a regular file; returns the descriptor.
int OpenRegular(const std::string& path, const std::string& what, off_t* size, FileStamp* stamp) {
  const std::string name = ClipForMessage(path);
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer. O_NOCTTY: a terminal
  // never becomes the controlling one. Neither changes how a regular file reads.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    throw InputError(name + ": cannot open the " + what + " (" + std::strerror(error) + ")");
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int error = errno;
    ::close(fd);
    throw InputError(name + ": cannot read the " + what + " (" + std::strerror(error) + ")");
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw InputError(name + ": is a directory, not a file");
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(name + ": is " + FileTypeName(st.st_mode) + ": the " + what + " must be a regular file");
  }
  *size = st.st_size;
  if (stamp) *stamp = StampOf(st);
  return fd;
}

// Reads at most `limit` bytes (fewer at end of file).
std::string ReadUpTo(int fd, std::size_t limit, std::size_t size_hint, const std::string& path, const std::string& what) {
  std::string text;
  text.reserve(std::min(limit, size_hint));
  char buffer[1 << 16];
  while (text.size() < limit) {
    const std::size_t want = std::min(sizeof buffer, limit - text.size());
    const ssize_t n = ::read(fd, buffer, want);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      throw InputError(ClipForMessage(path) + ": cannot read the " + what + " (" + std::strerror(error) + ")");
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace

const char* FileTypeName(unsigned st_mode) {
  switch (st_mode & S_IFMT) {
    case S_IFREG: return "a regular file";
    case S_IFDIR: return "a directory";
    case S_IFIFO: return "a FIFO (named pipe)";
    case S_IFCHR: return "a character device";
    case S_IFBLK: return "a block device";
    case S_IFSOCK: return "a socket";
    case S_IFLNK: return "a symbolic link";
    default: return "a special file";
  }
}

bool StampOfFile(const std::string& path, FileStamp* stamp) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return false;
  *stamp = StampOf(st);
  return true;
}

std::string ReadInputFile(const std::string& path, std::size_t max_bytes, const std::string& what, FileStamp* stamp) {
  off_t size = 0;
  const Descriptor fd(OpenRegular(path, what, &size, stamp));
  const auto too_large = [&] {
    return InputError(ClipForMessage(path) + ": larger than " + SizeText(max_bytes) + ", the most a " + what +
                      " may hold");
  };
  // The size stat reports refuses most large files at once; the read stops one byte past the cap
  // in case the file grew meanwhile.
  if (size > 0 && static_cast<std::size_t>(size) > max_bytes) throw too_large();
  std::string text = ReadUpTo(fd.get(), max_bytes + 1, static_cast<std::size_t>(size), path, what);
  if (text.size() > max_bytes) throw too_large();
  return text;
}

std::string ReadInputDescriptor(int fd, std::size_t max_bytes, const std::string& name, const std::string& what) {
  std::string text = ReadUpTo(fd, max_bytes + 1, 0, name, what);
  if (text.size() > max_bytes) {
    throw InputError(ClipForMessage(name) + ": more than " + SizeText(max_bytes) + ", the most a " + what + " may hold");
  }
  return text;
}

std::string ReadInputFileHead(const std::string& path, std::size_t max_bytes, const std::string& what) {
  off_t size = 0;
  const Descriptor fd(OpenRegular(path, what, &size, nullptr));
  return ReadUpTo(fd.get(), max_bytes, static_cast<std::size_t>(size), path, what);
}

}  // namespace magsim
