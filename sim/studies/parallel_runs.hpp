#pragma once
/// Independent runs of a study spread over threads: each thread takes the next index from a shared
/// counter (long and short runs balance out) and the job stores its result at that index, so a
/// study's files never depend on the thread count. The first exception stops the other threads from
/// starting new runs and is rethrown once they have finished the ones under way.
#include <cstddef>
#include <functional>
#include <string>

namespace magsim {

/// Calls job(i) for every i in [0, count) on `threads` threads (0: all cores), with a progress
/// display named `label` counting `unit`.
void RunIndexedInParallel(std::size_t count, int threads, const std::string& label, const std::string& unit,
                          const std::function<void(std::size_t)>& job);

}  // namespace magsim
