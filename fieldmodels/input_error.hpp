#pragma once
#include <stdexcept>
#include <string>

namespace magsim {

/// Bad user input (a file, a YAML key, a CLI flag, a date outside a model's validity).
/// The message already names the source (file:line or key) and the rule that was broken;
/// the CLI prints it and exits non-zero.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace magsim
