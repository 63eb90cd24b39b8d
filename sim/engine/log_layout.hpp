#pragma once
/// The columns of a loop log, declared at set-up: each has a name with its unit suffix and the
/// factor from the SI value the loop records to the unit written (rad → deg, T → nT). A loop
/// records one row of SI values per log sample (LogRow: numbers in column order, then the index of
/// the text column's value); the CSV writer scales and formats them (sim/outputs/csv_writer.hpp).
/// One text column at most, the last (the flight mode's name).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace magsim {

struct LogColumn {
  std::string name;   ///< with the unit suffix, e.g. "roll_deg"
  double scale{1.0};  ///< written value = recorded SI value · scale
};

class LogLayout {
 public:
  /// A numeric column; returns its slot in the row.
  std::size_t Add(std::string name, double scale = 1.0);
  /// Three numeric columns prefix_x…z + suffix (e.g. "Tc", "_Nm" → Tc_x_Nm, Tc_y_Nm, Tc_z_Nm); returns
  /// the slot of x.
  std::size_t AddXyz(const std::string& prefix, const std::string& suffix, double scale = 1.0);
  /// The text column (written last): its values, indexed by the row's last slot.
  void SetText(std::string name, std::vector<std::string> values);

  const std::vector<LogColumn>& numeric() const { return numeric_; }
  bool has_text() const { return !text_name_.empty(); }
  const std::string& text_name() const { return text_name_; }
  const std::vector<std::string>& text_values() const { return text_values_; }
  /// Doubles per row: the numeric columns, plus one for the text index when there is a text column.
  std::size_t width() const { return numeric_.size() + (has_text() ? 1 : 0); }
  /// The CSV header line, ending in '\n'.
  std::string Header() const;
  /// The slot of column `name`, or npos.
  std::size_t Find(const std::string& name) const;

 private:
  std::vector<LogColumn> numeric_;
  std::string text_name_;
  std::vector<std::string> text_values_;
};

/// One recorded row: width() doubles (SI values, then the text index).
using LogRow = std::span<const double>;

}  // namespace magsim
