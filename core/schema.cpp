#include "schema.hpp"

#include <cstdio>

namespace magsim::schema {

bool Range::Contains(double v) const {
  if (std::isnan(v)) return false;
  if (std::isinf(v)) return allow_infinity && v > 0.0;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string NumberText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  // "1e+06" → "1e6", "1e-05" → "1e-5": the way the limits are written in YAML and the docs.
  std::string t = text;
  const std::size_t e = t.find('e');
  if (e == std::string::npos) return t;
  std::string exponent = t.substr(e + 1);
  const bool negative = exponent[0] == '-';
  if (exponent[0] == '+' || negative) exponent.erase(0, 1);
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return t.substr(0, e + 1) + (negative ? "-" : "") + exponent;
}

std::string Range::Text(std::string_view unit) const {
  const std::string u = unit.empty() ? "" : " " + std::string(unit);
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  std::string text;
  if (has_lo && has_hi) {
    text = std::string("within ") + (lo_open ? "(" : "[") + NumberText(lo) + ", " + NumberText(hi) + (hi_open ? ")" : "]") + u;
  } else if (has_lo) {
    text = (lo_open ? "> " : "≥ ") + NumberText(lo) + u;
  } else if (has_hi) {
    text = (hi_open ? "< " : "≤ ") + NumberText(hi) + u;
  } else {
    text = "finite";
  }
  if (allow_infinity) text += " (.inf = no limit)";
  return text;
}

}  // namespace magsim::schema
