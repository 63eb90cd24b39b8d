#pragma once
/// How a message names an argument: as a command-line flag (`--interval-s`, `--degree 3`) or as a
/// Python keyword (`interval_s`, `degree=3`), so that the CLI and the Python module share their
/// checks and differ only in the spelling of the argument at fault.
#include <string>
#include <string_view>

#include "core/input_error.hpp"

namespace magsim {

struct ArgumentStyle {
  bool command_line{true};  ///< true: "--allow-outside-validity", "--degree 3"; false: "allow_outside_validity", "degree=3"

  /// The argument `snake_name` (e.g. "allow_outside_validity") as the caller spells it.
  std::string Name(std::string_view snake_name) const {
    if (!command_line) return std::string(snake_name);
    std::string flag = "--";
    for (const char c : snake_name) flag += c == '_' ? '-' : c;
    return flag;
  }
  /// The argument with its value, e.g. "--degree 3" or "degree=3" (the value clipped for messages).
  std::string With(std::string_view snake_name, std::string_view value) const {
    return Name(snake_name) + (command_line ? " " : "=") + ClipForMessage(value);
  }
};
inline constexpr ArgumentStyle kCommandLineArguments{true};
inline constexpr ArgumentStyle kPythonArguments{false};

}  // namespace magsim
