#pragma once
/// The append-only journal of finished runs that makes a campaign resumable after kill -9.
///
/// File `journal.txt` in the output directory:
///   line 1: `magsim-mc-journal v1 <fingerprint>`   (the campaign it belongs to)
///   line 2: the runs.csv header
///   then one line per finished run: `<runs.csv row>\t<FNV-1a hash of the row>`.
/// Each line goes to the kernel with one write(2) on an O_APPEND descriptor as soon as its run ends,
/// so a killed process loses at most the line being written. On reopening, a last line without its
/// newline or with a wrong hash (a torn write) is discarded and cut off; a bad line anywhere else
/// means the file was damaged and is an error. (kill -9 safety; surviving power loss would also need
/// fsync, which the campaign does not pay for.)
#include <map>
#include <string>

namespace magsim::mc {

class Journal {
 public:
  /// Creates `path` (resume = false; an existing journal is an error, so no campaign is overwritten
  /// by accident) or reopens it (resume = true; an absent journal starts fresh). Throws InputError
  /// when the journal belongs to another campaign or is damaged (a bad line before the last one, or
  /// any row whose field count differs from the header's: "file:line: expected N columns, found K").
  Journal(std::string path, const std::string& fingerprint, const std::string& header, bool resume);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  /// Rows already finished, by run index.
  const std::map<long long, std::string>& rows() const { return rows_; }
  /// Appends a finished run (not thread-safe: one writer).
  void Append(long long index, const std::string& row);
  /// Lines discarded as torn when the journal was reopened (0 or 1).
  int discarded_lines() const { return discarded_; }

 private:
  std::string path_;
  int fd_{-1};
  std::map<long long, std::string> rows_;
  int discarded_{0};
};

}  // namespace magsim::mc
