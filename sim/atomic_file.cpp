#include "atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "fieldmodels/input_error.hpp"

namespace magsim {

AtomicOutputFile::AtomicOutputFile(std::string path)
    : path_(std::move(path)), temp_path_(path_ + ".tmp." + std::to_string(::getpid())) {
  errno = 0;
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    // ofstream keeps no reason; errno from the failed open(2) does (e.g. "No such file or directory").
    const std::string reason = errno != 0 ? std::strerror(errno) : "unknown reason";
    throw InputError(path_ + ": cannot create the output file: " + reason + " (while creating " + temp_path_ + ")");
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(temp_path_, ec);
  }
}

void AtomicOutputFile::Commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) throw InputError(path_ + ": write failed (disk full?)");
  std::error_code ec;
  std::filesystem::rename(temp_path_, path_, ec);
  if (ec) throw InputError(path_ + ": cannot move the finished file into place: " + ec.message());
  committed_ = true;
}

void CreateOutputDirectory(const std::string& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec || !std::filesystem::is_directory(directory)) {
    throw InputError("--output " + directory + ": cannot create the output directory (" + ec.message() + ")");
  }
}

OutputDirectory::OutputDirectory(const std::string& directory) {
  namespace fs = std::filesystem;
  fs::path deepest = fs::path(directory).lexically_normal();
  if (!deepest.has_filename()) deepest = deepest.parent_path();  // "out/" names the same directory as "out"
  std::error_code ec;
  for (fs::path p = deepest; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created_.push_back(p);
    if (p == p.parent_path()) break;  // a root
  }
  CreateOutputDirectory(directory);
}

OutputDirectory::~OutputDirectory() {
  for (const std::filesystem::path& p : created_) {
    std::error_code ec;
    // remove() deletes only an empty directory; a non-empty one (the run succeeded, or another
    // writer is using it) ends the walk up.
    if (!std::filesystem::remove(p, ec)) break;
  }
}

}  // namespace magsim
