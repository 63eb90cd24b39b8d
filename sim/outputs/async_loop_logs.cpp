#include "async_loop_logs.hpp"

#include "sim/io/thread_placement.hpp"

#if defined(__x86_64__)
#include <emmintrin.h>
#endif

namespace magsim {
namespace {

// The samples cross from the simulation's core to the writer's and back (the buffers are reused).
// Measured on the CI machine kind: when the simulation rewrites a buffer whose cache
// lines still sit in the writer core's cache, each store has to take its line back from that core,
// which slowed the simulation by ~20 %. So the writer prefetches the lines it is about to read and
// evicts the ones it has read; the simulation's later stores then miss only to memory.
constexpr std::size_t kCacheLine = 64;

void Prefetch(const double* row, std::size_t width) {
  const char* p = reinterpret_cast<const char*>(row);
  for (std::size_t off = 0; off < width * sizeof(double); off += kCacheLine) __builtin_prefetch(p + off);
}

void EvictFromCaches(const void* data, std::size_t bytes) {
#if defined(__x86_64__)
  const char* p = static_cast<const char*>(data);
  for (std::size_t off = 0; off < bytes; off += kCacheLine) _mm_clflush(p + off);
#else
  (void)data;  // no portable eviction: correct, only slower
  (void)bytes;
#endif
}

}  // namespace

AsyncLoopLogs::AsyncLoopLogs(const std::vector<std::string>& paths, const LogLayout& layout, int digits)
    : width_(layout.width()), staging_(paths.size()) {
  for (const auto& p : paths) writers_.push_back(std::make_unique<LoopCsvWriter>(p, layout, digits));
  for (auto& s : staging_) s.reserve(kChunkSamples * width_);
  queue_.reserve(kMaxQueuedChunks);
  free_buffers_.reserve(kMaxQueuedChunks + 1);
  simulation_cpu_ = CurrentCpu();
  writer_ = std::thread([this] { WriterMain(); });
}

AsyncLoopLogs::~AsyncLoopLogs() { Stop(); }

void AsyncLoopLogs::RequestClose() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  writer_wake_.notify_one();
}

void AsyncLoopLogs::Stop() {
  RequestClose();
  if (writer_.joinable()) writer_.join();
}

void AsyncLoopLogs::Close() {
  // Every Push leaves its staging buffer empty, so a second Close() pushes nothing.
  for (std::size_t i = 0; i < staging_.size(); ++i) {
    if (!staging_[i].empty()) Push(i);
  }
  RequestClose();
}

void AsyncLoopLogs::Write(std::size_t loop, LogRow row) {
  Samples& staging = staging_[loop];
  staging.insert(staging.end(), row.begin(), row.end());
  if (staging.size() == kChunkSamples * width_) Push(loop);
}

AsyncLoopLogs::Samples AsyncLoopLogs::TakeFreeBuffer() {
  Samples buffer;
  if (free_buffers_.empty()) {
    buffer.reserve(kChunkSamples * width_);
  } else {
    buffer = std::move(free_buffers_.back());
    free_buffers_.pop_back();
  }
  return buffer;
}

void AsyncLoopLogs::Push(std::size_t loop) {
  std::unique_lock lock(mutex_);
  while (queue_.size() >= kMaxQueuedChunks && !error_) {
    producer_waiting_ = true;
    producer_wake_.wait(lock);
    producer_waiting_ = false;
  }
  if (error_) {  // Finish() rethrows it; the samples are of no use any more
    staging_[loop].clear();
    return;
  }
  queue_.push_back({loop, std::move(staging_[loop])});
  staging_[loop] = TakeFreeBuffer();
  simulation_cpu_ = CurrentCpu();  // for the writer's placement check
  // No notification: the writer polls (see WriterMain).
}

void AsyncLoopLogs::WriterMain() {
  std::unique_lock lock(mutex_);
  while (true) {
    // Sharing a CPU with the simulation halves its speed (measured: a new thread often starts on
    // its creator's CPU and stayed there in 2 of 6 runs, 45 ms instead of 27 ms), so the writer
    // moves off the simulation's CPU at start and whenever it finds itself there again.
    if (const int cpu = simulation_cpu_; cpu >= 0 && CurrentCpu() == cpu) {
      lock.unlock();
      MoveOffCpu(cpu);
      lock.lock();
    }
    // The writer wakes itself on a timer instead of being woken per chunk: a wake-up from the
    // simulation thread is a system call and an interrupt to the other core, a few µs each on the
    // CI machine kind, and they added ~10 % to a logged run. The queue holds more than one period.
    if (queue_.empty() && !closing_) writer_wake_.wait_for(lock, kPollPeriod);
    if (queue_.empty()) {
      if (closing_) return;  // closing and drained
      continue;
    }
    Chunk chunk = std::move(queue_.front());
    queue_.erase(queue_.begin());
    const bool wake_producer = producer_waiting_;
    lock.unlock();
    if (wake_producer) producer_wake_.notify_one();
    try {
      const Samples& samples = chunk.samples;
      const std::size_t rows = samples.size() / width_;
      for (std::size_t i = 0; i < rows; ++i) {
        if (i + 2 < rows) Prefetch(samples.data() + (i + 2) * width_, width_);
        writers_[chunk.loop]->Write(LogRow(samples.data() + i * width_, width_));
      }
      EvictFromCaches(samples.data(), samples.size() * sizeof(double));
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      queue_.clear();
      lock.unlock();
      producer_wake_.notify_one();
      return;
    }
    chunk.samples.clear();  // keeps its capacity
    lock.lock();
    free_buffers_.push_back(std::move(chunk.samples));
  }
}

void AsyncLoopLogs::Finish() {
  Close();
  Stop();
  if (error_) std::rethrow_exception(error_);
  for (auto& w : writers_) w->Commit();
}

}  // namespace magsim
