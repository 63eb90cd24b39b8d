#pragma once
/// Range checks for the Validate() of configuration structs: each throws InputError with the message
/// "<field>: must be in [lo, hi] <unit>, got <value>" (a parenthesis for an open end), the form the
/// schema layer prefixes with the file, line and key. NaN is outside every range. Values are printed
/// in their shortest exact form (std::to_chars), so 10.0000001 does not show as 10.
#include <string>
#include <string_view>

namespace magsim {

enum class LowerBound { kClosed, kOpen };

/// lo ≤ value ≤ hi (lo < value ≤ hi with LowerBound::kOpen); hi may be +inf.
void CheckRange(double value, double lo, double hi, std::string_view field, std::string_view unit,
                LowerBound lower = LowerBound::kClosed);

/// Throws InputError "<field>: <rule>" when `ok` is false (for rules that are not a range).
void CheckRule(bool ok, std::string_view field, std::string_view rule);

/// Shortest decimal text that reads back as `value` ("inf", "-inf", "nan" for those).
std::string FormatShortest(double value);

}  // namespace magsim
