#pragma once
/// Fast text for the CSV logs: a double with a chosen number of significant digits, exactly as C's
/// printf("%.*g", digits, value) prints it (round to nearest, ties to even; trailing zeros and a
/// bare decimal point removed; fixed notation when −4 ≤ exponent < digits, else d.ddde±XX).
///
/// Why not std::to_chars: its shortest round-trip form costs ~2× as much per number
/// (BM_FormatLogValues), and at 1 Hz for three loops the text of the logs was more work than the
/// simulation itself. Here, for up to 9 digits, the common case is one multiplication or
/// division by an exact power of ten, a rounding whose correctness is checked, and the digits made
/// eight at a time in one 64-bit word. Every value whose correct rounding cannot be proven from that
/// single rounded product (ties and near-ties, magnitudes beyond 1e±22 of the digits, infinities,
/// NaN, more than 9 digits) goes to std::to_chars(general, digits), which is exact.
/// tests/sim/io/general_format_test.cpp checks every precision against snprintf.
#include <span>
#include <string>

namespace magsim {

/// Longest text FormatGeneral can produce: sign, 17 digits, point, "e-308".
inline constexpr int kMaxGeneralChars = 1 + 17 + 1 + 5;

/// Writes `value` with `digits` (1–17) significant digits at `first` and returns one past the last
/// character. The caller provides kMaxGeneralChars bytes: bytes after the returned end may have
/// been overwritten (the fast path stores whole words).
char* FormatGeneral(char* first, double value, int digits);

/// Shortest text that reads back as exactly the same double (std::to_chars): summaries, tables
/// and the `magsim field` output, where full precision matters more than speed.
std::string FormatDouble(double value);

/// One CSV line: the values through FormatGeneral, separated by commas, ended by a newline. The
/// caller provides values.size() · (kMaxGeneralChars + 1) + 1 bytes at `first`; returns the end.
char* FormatGeneralRow(char* first, std::span<const double> values, int digits);

}  // namespace magsim
