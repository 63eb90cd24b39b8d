#pragma once
/// The one check for broken internal invariants (a bug in magsim, never bad user input: that is
/// InputError, core/input_error.hpp). Always on, in Release builds too: it prints the file, line,
/// the failed condition and a message to stderr and aborts, so a violated precondition can never
/// turn into a silently wrong number. Use it where a check is cheap against the work it guards;
/// an expensive check belongs in a test.
///   MAGSIM_CHECK(steps_per_period >= 1, "the control period is a whole number of steps");
#include <cstdio>
#include <cstdlib>

namespace magsim::detail {

[[noreturn]] inline void CheckFailed(const char* file, int line, const char* condition, const char* message) {
  std::fprintf(stderr, "magsim: internal error: %s:%d: check '%s' failed: %s (please report this)\n", file, line,
               condition, message);
  std::abort();
}

}  // namespace magsim::detail

#define MAGSIM_CHECK(condition, message)                                                    \
  do {                                                                                      \
    if (!(condition)) ::magsim::detail::CheckFailed(__FILE__, __LINE__, #condition, message); \
  } while (false)
