#pragma once
/// The one CSV text writer of magsim: every CSV file (loop logs aside, whose numbers take the fixed-
/// digit fast path of general_format.hpp, the study tables, summary.csv, runs.csv and histogram.csv,
/// `magsim field` and `magsim orbit` output) is written through these cells and lines, so that every
/// file follows the same rules:
///   numbers      shortest text that reads back to the same double (FormatDouble); a number that is
///                not finite is written as an empty cell, never as nan or inf;
///   whole numbers in decimal;
///   text         as it is, unless it holds a comma or a quote: then quoted, quotes doubled (RFC 4180);
///                line breaks and tabs become spaces, so that one row is always one line (the Monte
///                Carlo journal relies on it);
///   empty        an empty cell (a value that does not exist: a loop that never settled).
#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace magsim {

class CsvCell {
 public:
  CsvCell(double value);             // NOLINT(google-explicit-constructor): rows read like lists
  CsvCell(int value);                // NOLINT
  CsvCell(long long value);          // NOLINT
  CsvCell(std::size_t value);        // NOLINT
  CsvCell(const char* text);         // NOLINT
  CsvCell(const std::string& text);  // NOLINT
  static CsvCell Empty() { return CsvCell(""); }
  const std::string& text() const { return text_; }

 private:
  std::string text_;  ///< already in CSV form
};

/// The cells joined by commas and ended by '\n'.
std::string CsvLine(std::span<const CsvCell> cells);
inline std::string CsvLine(std::initializer_list<CsvCell> cells) {
  return CsvLine(std::span<const CsvCell>(cells.begin(), cells.size()));
}
/// A header line of column names (with their unit suffixes).
std::string CsvHeader(std::span<const std::string> names);

}  // namespace magsim
