#pragma once
// The message of the InputError that f() throws, or "(no error)": for tests of Validate() and other
// input checks that compare the whole message.
#include <string>

#include "core/input_error.hpp"

namespace magsim::test {

template <class F>
std::string InputErrorMessage(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace magsim::test
