#pragma once
// The message a config's Validate() throws, for the control/laws tests of "<field>: <rule>".
#include <string>

#include "core/input_error.hpp"

namespace magsim::laws_test {

/// The InputError message of config.Validate(), or "accepted" when it does not throw.
template <class Config>
std::string ValidateMessage(const Config& config) {
  try {
    config.Validate();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

/// True when `message` starts with "<field>: " (the form every Validate() uses).
inline bool NamesField(const std::string& message, const std::string& field) {
  return message.rfind(field + ": ", 0) == 0;
}

}  // namespace magsim::laws_test
