#include "async_loop_logs.hpp"

namespace magsim {

AsyncLoopLogs::AsyncLoopLogs(const std::vector<std::string>& paths) : staging_(paths.size()) {
  for (const auto& p : paths) writers_.push_back(std::make_unique<LoopCsvWriter>(p));
  for (auto& s : staging_) s.reserve(kChunkSamples);
  writer_ = std::thread([this] { WriterMain(); });
}

AsyncLoopLogs::~AsyncLoopLogs() { Stop(); }

void AsyncLoopLogs::Stop() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (writer_.joinable()) writer_.join();
}

void AsyncLoopLogs::Write(std::size_t loop, const LoopSample& sample) {
  staging_[loop].push_back(sample);
  if (staging_[loop].size() == kChunkSamples) Push(loop);
}

void AsyncLoopLogs::Push(std::size_t loop) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < kMaxQueuedChunks || error_; });
  if (error_) return;  // Finish() rethrows it
  queue_.push_back({loop, std::move(staging_[loop])});
  if (free_buffers_.empty()) {
    staging_[loop] = {};
    staging_[loop].reserve(kChunkSamples);
  } else {
    staging_[loop] = std::move(free_buffers_.back());
    free_buffers_.pop_back();
  }
  lock.unlock();
  changed_.notify_all();
}

void AsyncLoopLogs::WriterMain() {
  while (true) {
    Chunk chunk;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;  // closing and drained
      chunk = std::move(queue_.front());
      queue_.erase(queue_.begin());
    }
    changed_.notify_all();
    try {
      for (const LoopSample& s : chunk.samples) writers_[chunk.loop]->Write(s);
      chunk.samples.clear();  // keeps its capacity
      std::lock_guard lock(mutex_);
      free_buffers_.push_back(std::move(chunk.samples));
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
  }
}

void AsyncLoopLogs::Finish() {
  for (std::size_t i = 0; i < staging_.size(); ++i) {
    if (!staging_[i].empty()) Push(i);
  }
  Stop();
  if (error_) std::rethrow_exception(error_);
  for (auto& w : writers_) w->Commit();
}

}  // namespace magsim
