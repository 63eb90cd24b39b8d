#include "sim/studies/parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "sim/io/progress.hpp"

namespace magsim {

void RunIndexedInParallel(std::size_t count, int threads, const std::string& label, const std::string& unit,
                          const std::function<void(std::size_t)>& job) {
  Progress progress(label, unit, static_cast<long long>(count), true, 1.0);
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  const auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        job(i);
        const std::lock_guard<std::mutex> lock(mutex);
        progress.Tick();
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = count;
      }
    }
  };
  const int n = std::max(1, threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()));
  {
    std::vector<std::jthread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(work);
    work();
  }
  if (failure) std::rethrow_exception(failure);
  progress.Finish(false);
}

}  // namespace magsim
