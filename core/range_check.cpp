#include "range_check.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "core/input_error.hpp"

namespace magsim {

std::string FormatShortest(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];  // the longest shortest form of a double is 24 characters
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

void CheckRange(double value, double lo, double hi, std::string_view field, std::string_view unit, LowerBound lower) {
  const bool above_lo = lower == LowerBound::kOpen ? value > lo : value >= lo;
  if (above_lo && value <= hi) return;
  std::string message(field);
  message += ": must be in ";
  message += lower == LowerBound::kOpen ? "(" : "[";
  message += FormatShortest(lo);
  message += ", ";
  message += FormatShortest(hi);
  message += "]";
  if (!unit.empty()) {
    message += " ";
    message += unit;
  }
  message += ", got ";
  message += FormatShortest(value);
  throw InputError(message);
}

void CheckRule(bool ok, std::string_view field, std::string_view rule) {
  if (ok) return;
  std::string message(field);
  message += ": ";
  message += rule;
  throw InputError(message);
}

}  // namespace magsim
