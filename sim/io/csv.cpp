#include "csv.hpp"

#include <cmath>

#include "sim/io/general_format.hpp"

namespace magsim {
namespace {

std::string TextCell(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

CsvCell::CsvCell(double value) : text_(std::isfinite(value) ? FormatDouble(value) : std::string()) {}
CsvCell::CsvCell(int value) : text_(std::to_string(value)) {}
CsvCell::CsvCell(long long value) : text_(std::to_string(value)) {}
CsvCell::CsvCell(std::size_t value) : text_(std::to_string(value)) {}
CsvCell::CsvCell(const char* text) : text_(TextCell(text)) {}
CsvCell::CsvCell(const std::string& text) : text_(TextCell(text)) {}

std::string CsvLine(std::span<const CsvCell> cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    line += cells[i].text();
  }
  return line + '\n';
}

std::string CsvHeader(std::span<const std::string> names) {
  std::vector<CsvCell> cells(names.begin(), names.end());
  return CsvLine(cells);
}

}  // namespace magsim
