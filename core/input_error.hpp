#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace magsim {

/// Bad user input (a file, a YAML key, a CLI flag, a date outside a model's validity).
/// The message already names the source (file:line or key) and the rule that was broken;
/// the CLI prints it and exits with status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Longest part of an offending value a message quotes [bytes].
inline constexpr std::size_t kMaxQuotedValueBytes = 80;

/// `value` for an error message: cut after kMaxQuotedValueBytes bytes (at a UTF-8 character
/// boundary) with "… (N bytes)" appended, control characters shown as '?', and in double quotes
/// when `quoted`, so that a 20 MB CSV cell or a binary line never floods the terminal. Never throws
/// except std::bad_alloc.
inline std::string ClipForMessage(std::string_view value, bool quoted = false) {
  std::size_t keep = value.size();
  if (keep > kMaxQuotedValueBytes) {
    keep = kMaxQuotedValueBytes;
    while (keep > 0 && (static_cast<unsigned char>(value[keep]) & 0xC0) == 0x80) --keep;  // not inside a character
  }
  std::string clipped = quoted ? "\"" : "";
  for (std::size_t i = 0; i < keep; ++i) {
    const unsigned char c = static_cast<unsigned char>(value[i]);
    clipped += c < 0x20 || c == 0x7F ? '?' : static_cast<char>(c);
  }
  if (quoted) clipped += '"';
  if (keep < value.size()) clipped += "… (" + std::to_string(value.size()) + " bytes)";
  return clipped;
}

/// ClipForMessage in double quotes, for values that may be empty or hold spaces.
inline std::string QuoteForMessage(std::string_view value) { return ClipForMessage(value, true); }

}  // namespace magsim
