#pragma once
/// Per-loop CSV logs written by a background thread, so formatting text does not slow the
/// simulation: the simulation thread only copies each LoopSample into a chunk; full chunks go
/// through a bounded queue (memory stays constant whatever the duration: the producer waits when
/// the writer falls behind) to one writer thread that formats and writes them. Files are atomic
/// (AtomicOutputFile): they appear under their names only after Finish().
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sim/closed_loop.hpp"
#include "sim/run_outputs.hpp"

namespace magsim {

class AsyncLoopLogs {
 public:
  explicit AsyncLoopLogs(const std::vector<std::string>& paths);
  ~AsyncLoopLogs();  // without Finish(): stops the writer and discards the temporary files
  AsyncLoopLogs(const AsyncLoopLogs&) = delete;
  AsyncLoopLogs& operator=(const AsyncLoopLogs&) = delete;

  void Write(std::size_t loop, const LoopSample& sample);
  /// Drains the queue, joins the writer and commits every file; rethrows a writer error.
  void Finish();

 private:
  struct Chunk {
    std::size_t loop;
    std::vector<LoopSample> samples;
  };
  static constexpr std::size_t kChunkSamples = 256;
  static constexpr std::size_t kMaxQueuedChunks = 32;

  void Push(std::size_t loop);
  void WriterMain();
  void Stop();

  std::vector<std::unique_ptr<LoopCsvWriter>> writers_;
  std::vector<std::vector<LoopSample>> staging_;  // per loop, owned by the simulation thread
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Chunk> queue_;
  // Emptied sample buffers handed back by the writer: reusing them avoids a fresh allocation (and
  // its page faults, 10 % of a logged run's time before this) for every chunk.
  std::vector<std::vector<LoopSample>> free_buffers_;
  bool closing_{false};
  std::exception_ptr error_;
  std::thread writer_;
};

}  // namespace magsim
