#pragma once
/// The text of a configured number, as the echoes write it back: the shortest decimal that the
/// loader turns into exactly the same SI value (value_SI = text · to_si). 30° is written as 30,
/// not as the 29.999999999999996 that rad · 180/π gives, and re-reading the echo reproduces every
/// value bit for bit (tested over random values and units).
#include <string>

namespace magsim::config {

/// `.inf` / `-.inf` for infinities; never called with NaN (no configured value is NaN).
std::string WrittenNumber(double value_si, double to_si);
/// The double the loader reads from WrittenNumber(value_si, to_si), in the written unit.
double WrittenValue(double value_si, double to_si);

}  // namespace magsim::config
