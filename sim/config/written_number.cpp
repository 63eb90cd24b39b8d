#include "written_number.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "core/check.hpp"
#include "sim/io/general_format.hpp"

namespace magsim::config {

std::string WrittenNumber(double si, double to_si) {
  MAGSIM_CHECK(!std::isnan(si), "a configured value is NaN");
  if (std::isinf(si)) return si > 0 ? ".inf" : "-.inf";
  if (to_si == 1.0) return FormatDouble(si);
  // The loader computes si = fl(typed · to_si), so typed lies within a few ulps of si / to_si: try
  // that quotient and its neighbours, each at increasing precision, and keep the shortest text that
  // maps back to si.
  const double y = si / to_si;
  std::string best;
  auto try_candidate = [&](double c) {
    for (int digits = 1; digits <= 17; ++digits) {
      char text[40];
      std::snprintf(text, sizeof text, "%.*g", digits, c);
      const double parsed = std::strtod(text, nullptr);
      if (parsed * to_si == si) {
        // %g picks an exponent for 500 at one digit ("5e+02"); the plain shortest text of the same
        // double is then shorter or as short, and reads better.
        std::string t = text;
        const std::string plain = FormatDouble(parsed);
        if (plain.size() <= t.size()) t = plain;
        if (best.empty() || t.size() < best.size()) best = t;
        return;
      }
    }
  };
  try_candidate(y);
  double up = y, down = y;
  for (int ulps = 1; ulps <= 4; ++ulps) {
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
    try_candidate(up);
    try_candidate(down);
  }
  MAGSIM_CHECK(!best.empty(), "no decimal text reproduces a configured value");
  return best;
}

double WrittenValue(double si, double to_si) {
  if (std::isinf(si)) return si;
  return std::strtod(WrittenNumber(si, to_si).c_str(), nullptr);
}

}  // namespace magsim::config
