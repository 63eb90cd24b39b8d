#pragma once
/// The message of the InputError that `f()` throws, or "" when it accepts: for tests of the
/// "<field>: <rule>" messages of the configuration structs' Validate().
#include <string>

#include "core/input_error.hpp"

namespace magsim_test {

template <typename F>
std::string InputErrorMessage(F&& f) {
  try {
    f();
  } catch (const magsim::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace magsim_test
