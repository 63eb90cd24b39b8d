#include "journal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/input_error.hpp"
#include "core/input_file.hpp"
#include "sim/montecarlo/campaign_spec.hpp"
#include "sim/montecarlo/run_row.hpp"

namespace magsim::mc {
namespace {

namespace fs = std::filesystem;
const std::string kMagic = "magsim-mc-journal v1 ";

void WriteAll(int fd, const std::string& data, const std::string& path) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(ClipForMessage(path) + ": cannot append to the journal (" + std::strerror(errno) + ")");
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

Journal::Journal(std::string path, const std::string& fingerprint, const std::string& header, bool resume)
    : path_(std::move(path)) {
  // Only a regular file is a journal: a link, a FIFO or a directory of that name is the user's and
  // is neither read through nor replaced.
  struct stat st {};
  const bool exists = ::lstat(path_.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode)) {
    throw InputError(ClipForMessage(path_) + ": is " + FileTypeName(st.st_mode) +
                     ", not a journal magsim wrote; move it away or choose another --output");
  }
  if (exists && !resume) {
    throw InputError(ClipForMessage(path_) + ": the output directory already holds a campaign journal; pass --resume to continue "
                     "it or choose another --output");
  }
  std::uintmax_t keep_bytes = 0;
  const std::size_t header_columns = SplitCsvLine(header).size();
  if (exists) {
    const std::string text = ReadInputFile(path_, kMaxCampaignFileBytes, "journal");
    std::size_t pos = 0;
    int line_no = 0;
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      const bool complete = nl != std::string::npos;
      const std::string line = text.substr(pos, complete ? nl - pos : std::string::npos);
      const std::size_t next = complete ? nl + 1 : text.size();
      ++line_no;
      const std::string where = ClipForMessage(path_) + ":" + std::to_string(line_no);
      bool valid = complete;
      if (line_no <= 2 && !complete) break;  // killed while the header was written: start over
      if (line_no == 1) {
        if (line != kMagic + fingerprint) {
          throw InputError(where + ": this journal belongs to a different campaign (config, base scenario, runs or "
                           "--set changed); resume it with the original inputs or choose another --output");
        }
      } else if (line_no == 2) {
        if (line != header) throw InputError(where + ": journal header does not match the campaign");
      } else {
        const std::size_t tab = line.rfind('\t');
        valid = valid && tab != std::string::npos && HashHex(line.substr(0, tab)) == line.substr(tab + 1);
        const long long index = valid ? RowIndex(line) : -1;
        if (index < 0) valid = false;
        if (!valid) {
          if (next < text.size()) throw InputError(where + ": damaged journal line (not the last one; not a torn write)");
          ++discarded_;
          break;
        }
        // A row whose hash is right but whose fields do not fit the header was written so, not torn.
        SplitCsvRow(line.substr(0, tab), header_columns, where);
        rows_[index] = line.substr(0, tab);
      }
      pos = next;
      if (line_no >= 2) keep_bytes = pos;  // a journal is usable once its header is complete
    }
  }
  if (keep_bytes == 0) {
    rows_.clear();
    const std::string start = kMagic + fingerprint + "\n" + header + "\n";
    // O_NOFOLLOW: a link put there meanwhile is not written through.
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw InputError(ClipForMessage(path_) + ": cannot create the journal (" + std::strerror(errno) + ")");
    try {
      WriteAll(fd, start, path_);
    } catch (...) {
      ::close(fd);
      throw;
    }
    ::close(fd);
  } else {
    fs::resize_file(path_, keep_bytes);  // cut a torn tail so appends start on a line boundary
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
  if (fd_ < 0) throw InputError(ClipForMessage(path_) + ": cannot open the journal (" + std::strerror(errno) + ")");
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::Append(long long index, const std::string& row) {
  WriteAll(fd_, row + "\t" + HashHex(row) + "\n", path_);
  rows_[index] = row;
}

}  // namespace magsim::mc
