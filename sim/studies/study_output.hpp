#pragma once
/// The files of one `magsim study` run: CSV tables (a header with units, then rows) and summary.json.
/// Everything is kept in memory until Commit, which writes the files into a staging directory that
/// then replaces the output directory as a whole (sim/io/output_directory.hpp), so a failing study
/// (bad configuration, model outside its validity) leaves no output at all, and a crash or a signal
/// leaves neither a half-written file nor a directory mixing two runs.
#include <initializer_list>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sim/io/csv.hpp"
#include "sim/io/json_writer.hpp"

namespace magsim {

class CsvTable {
 public:
  CsvTable(std::string file_name, std::vector<std::string> columns);
  /// Aborts (internal invariant) when the row length differs from the header's.
  void AddRow(const std::vector<CsvCell>& cells);
  const std::string& file_name() const { return file_name_; }
  const std::string& text() const { return text_; }
  std::size_t rows() const { return rows_; }

 private:
  std::string file_name_;
  std::size_t columns_;
  std::size_t rows_{0};
  std::string text_;
};

class StudyOutput {
 public:
  StudyOutput();
  /// A new table written as `<directory>/<file_name>`; the reference stays valid until Commit.
  CsvTable& Table(const std::string& file_name, const std::vector<std::string>& columns);
  /// The summary document (the caller opens and closes its top-level object).
  JsonWriter& summary() { return summary_writer_; }
  /// File names that Commit will write, tables first, then summary.json.
  std::vector<std::string> FileNames() const;
  /// Writes every file and puts the directory in place; throws InputError if it cannot.
  void Commit(const std::string& directory);

 private:
  std::vector<std::unique_ptr<CsvTable>> tables_;
  std::ostringstream summary_text_;
  JsonWriter summary_writer_;
};

}  // namespace magsim
