// A small pool of worker threads behind one call, parallelFor, over a fixed partition of the index range:
// chunks have the same boundaries whatever the thread count, each chunk writes only its own outputs, and
// reductions add the chunks' partial sums in chunk order. That is what makes the solver's results
// bit-identical for any number of threads.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace seamster::sim {

class WorkerPool {
 public:
  /// Items per chunk: fixed, so the partition never depends on the thread count.
  static constexpr int kChunk = 256;

  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Calls body(begin, end) for consecutive chunks covering [0, count), possibly on several threads.
  void parallelFor(int count, const std::function<void(int, int)>& body);
  /// Σ term(i) over [0, count), summed per chunk and then over chunks in order (deterministic). A template,
  /// so the term is inlined into the chunk's loop: CG calls it on every vertex three times an iteration.
  template <class Term>
  double parallelSum(int count, const Term& term) {
    const int chunks = (count + kChunk - 1) / kChunk;
    partials_.assign(static_cast<std::size_t>(std::max(chunks, 0)), 0.0);
    parallelFor(count, [&](int begin, int end) {
      double s = 0.0;
      for (int i = begin; i < end; ++i) s += term(i);
      partials_[static_cast<std::size_t>(begin / kChunk)] = s;
    });
    double total = 0.0;
    for (double p : partials_) total += p;
    return total;
  }

 private:
  void workerLoop();
  void runChunks();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int, int)>* body_ = nullptr;
  int count_ = 0, nextChunk_ = 0, chunksLeft_ = 0;
  long generation_ = 0;
  bool stopping_ = false;
  std::vector<double> partials_;
};

}  // namespace seamster::sim
