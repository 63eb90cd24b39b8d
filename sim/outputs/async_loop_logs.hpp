#pragma once
/// Per-loop CSV logs written by a background thread, so formatting text does not slow the
/// simulation: the simulation thread only copies each log row into a small chunk; full chunks
/// go through a bounded queue to one writer thread that formats and writes them. Files are atomic
/// (AtomicOutputFile): they appear under their names only after Finish().
///
/// Sized for a machine where a fresh page costs ~10 µs to touch and a cross-core wake-up a few µs
/// (measured on the CI machine kind): the sample buffers are small and recycled, so
/// memory stays constant whatever the duration (at most kMaxQueuedChunks queued, one being
/// written, one staging per loop; the producer waits when the queue is full), and the simulation
/// thread never wakes the writer, which polls every kPollPeriod instead.
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sim/engine/closed_loop.hpp"
#include "sim/outputs/run_outputs.hpp"

namespace magsim {

class AsyncLoopLogs {
 public:
  /// One CSV per path, with `layout`'s columns and `digits` significant digits (LoopCsvWriter).
  AsyncLoopLogs(const std::vector<std::string>& paths, const LogLayout& layout, int digits);
  ~AsyncLoopLogs();  // without Finish(): stops the writer and discards the temporary files
  AsyncLoopLogs(const AsyncLoopLogs&) = delete;
  AsyncLoopLogs& operator=(const AsyncLoopLogs&) = delete;

  void Write(std::size_t loop, LogRow row);
  /// Hands over the last samples and lets the writer drain without waiting for it, so the caller
  /// can do other work meanwhile. No Write() after this.
  void Close();
  /// Close(), then waits for the writer and commits every file; rethrows a writer error.
  void Finish();

 private:
  using Samples = std::vector<double>;  ///< rows of width_ doubles
  struct Chunk {
    std::size_t loop;
    Samples samples;
  };
  static constexpr std::size_t kChunkSamples = 64;     // rows per chunk: 12 KB at 24 columns
  static constexpr std::size_t kMaxQueuedChunks = 32;  // the producer waits beyond this
  static constexpr std::chrono::microseconds kPollPeriod{250};  // the writer's wake-up period

  void Push(std::size_t loop);
  Samples TakeFreeBuffer();  // with the lock held
  void WriterMain();
  void RequestClose();
  void Stop();

  std::size_t width_;  ///< doubles per row
  std::vector<std::unique_ptr<LoopCsvWriter>> writers_;
  std::vector<Samples> staging_;  // per loop, owned by the simulation thread
  std::mutex mutex_;
  std::condition_variable writer_wake_, producer_wake_;
  std::vector<Chunk> queue_;
  std::vector<Samples> free_buffers_;  // emptied chunks handed back by the writer, reused
  bool producer_waiting_{false}, closing_{false};
  std::exception_ptr error_;
  int simulation_cpu_{-1};  // where the simulation thread ran at its last Push (or construction)
  std::thread writer_;
};

}  // namespace magsim
