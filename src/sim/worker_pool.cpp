#include "worker_pool.h"

#include <algorithm>

namespace seamster::sim {

WorkerPool::WorkerPool(int threads) {
  for (int i = 1; i < std::max(1, threads); ++i) workers_.emplace_back([this] { workerLoop(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkerPool::runChunks() {
  // Take chunks one at a time until none are left; which thread runs a chunk does not matter.
  for (;;) {
    int chunk;
    {
      std::lock_guard lock(mutex_);
      if (nextChunk_ * kChunk >= count_) return;
      chunk = nextChunk_++;
    }
    const int begin = chunk * kChunk;
    (*body_)(begin, std::min(count_, begin + kChunk));
    std::lock_guard lock(mutex_);
    if (--chunksLeft_ == 0) done_.notify_all();
  }
}

void WorkerPool::workerLoop() {
  long seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    runChunks();
  }
}

void WorkerPool::parallelFor(int count, const std::function<void(int, int)>& body) {
  if (count <= 0) return;
  if (workers_.empty() || count <= kChunk) {
    for (int begin = 0; begin < count; begin += kChunk) body(begin, std::min(count, begin + kChunk));
    return;
  }
  {
    std::lock_guard lock(mutex_);
    body_ = &body;
    count_ = count;
    nextChunk_ = 0;
    chunksLeft_ = (count + kChunk - 1) / kChunk;
    ++generation_;
  }
  wake_.notify_all();
  runChunks();
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return chunksLeft_ == 0; });
  body_ = nullptr;
}

}  // namespace seamster::sim
