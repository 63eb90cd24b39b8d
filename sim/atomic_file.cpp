#include "atomic_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "fieldmodels/input_error.hpp"

namespace magsim {

AtomicOutputFile::AtomicOutputFile(std::string path)
    : path_(std::move(path)), temp_path_(path_ + ".tmp." + std::to_string(::getpid())) {
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_ + ": cannot create output file (" + temp_path_ + ")");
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

}  // namespace magsim
