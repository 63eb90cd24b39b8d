#include "study_output.hpp"
#include "core/check.hpp"

#include <filesystem>

#include "core/input_error.hpp"
#include "sim/io/atomic_file.hpp"
#include "sim/io/general_format.hpp"
#include "sim/io/output_directory.hpp"

namespace magsim {
namespace fs = std::filesystem;

CsvTable::CsvTable(std::string file_name, std::vector<std::string> columns)
    : file_name_(std::move(file_name)), columns_(columns.size()), text_(CsvHeader(columns)) {}

void CsvTable::AddRow(const std::vector<CsvCell>& cells) {
  MAGSIM_CHECK(cells.size() == columns_, "a study row has one cell per column");
  text_ += CsvLine(cells);
  ++rows_;
}

StudyOutput::StudyOutput() : summary_writer_(summary_text_) {}

CsvTable& StudyOutput::Table(const std::string& file_name, const std::vector<std::string>& columns) {
  tables_.push_back(std::make_unique<CsvTable>(file_name, columns));
  return *tables_.back();
}

std::vector<std::string> StudyOutput::FileNames() const {
  std::vector<std::string> names;
  for (const auto& t : tables_) names.push_back(t->file_name());
  names.push_back("summary.json");
  return names;
}

void StudyOutput::Commit(const std::string& directory) {
  // The files go into a staging directory that replaces `directory` as a whole
  // (sim/io/output_directory.hpp): a failed write leaves the old directory as it was.
  StagedOutputDirectory staged(directory);
  const fs::path stage = staged.path();
  for (const auto& t : tables_) {
    AtomicOutputFile file((stage / t->file_name()).string());
    file.stream() << t->text();
    file.Commit();
  }
  AtomicOutputFile summary((stage / "summary.json").string());
  summary.stream() << summary_text_.str();
  summary.Commit();
  staged.Commit();
}

}  // namespace magsim
