#pragma once
/// The published tables and reference values of tests/data/ as rows of numbers: '#' lines are
/// provenance, the first other line is the header, then one row per line. Columns listed in
/// `text_columns` are not parsed (they read as 0); every other cell must parse as a number.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/test_support.hpp"

namespace magsim_test {

struct DataTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  ///< text columns hold 0 here
};

inline DataTable ReadDataTable(const std::string& name, std::size_t expected_columns,
                               const std::vector<std::size_t>& text_columns = {}) {
  DataTable table;
  for (const std::string& line : NonEmptyLines(ReadText(TestDataFile(name)))) {
    if (line[0] == '#') continue;
    const std::vector<std::string> cells = SplitCsv(line);
    if (cells.size() != expected_columns) {
      throw std::runtime_error(name + ": a line without " + std::to_string(expected_columns) + " columns: " + line);
    }
    if (table.header.empty()) {
      table.header = cells;
      continue;
    }
    std::vector<double> row(cells.size(), 0.0);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      bool is_text = false;
      for (std::size_t t : text_columns) is_text = is_text || t == k;
      if (!is_text) row[k] = std::stod(cells[k]);
    }
    table.rows.push_back(row);
  }
  return table;
}

}  // namespace magsim_test
