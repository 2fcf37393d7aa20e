// BuildPool: threads started once and kept, that run the stages of a plan (the threads of
// WaveInstance::build_parallel). Each run wakes them, every thread (the caller's included)
// takes chunks of each stage's items, and a barrier closes each stage. The pool knows only
// stage and item counts; what an item is, the StageJob it is given says. No allocation after
// the pool is made; the destructor wakes the threads with a stop flag and joins them.
#pragma once

#include <atomic>
#include <barrier>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

namespace breakwave {

// The work of one run: items of each stage, called on the pool's threads.
class StageJob {
 public:
  // Items [begin, end) of `stage` on thread `thread` (0 is the caller's, < BuildPool::threads()).
  virtual void run(uint32_t stage, uint32_t begin, uint32_t end, uint32_t thread) = 0;
  // Once per stage, when every thread is done with it: the stage's wall time.
  virtual void stage_done(uint32_t stage, double ms) = 0;

 protected:
  ~StageJob() = default;
};

class BuildPool {
 public:
  // Starts up to threads - 1 threads (fewer if the system refuses some; threads() tells).
  explicit BuildPool(uint32_t threads);
  ~BuildPool();
  BuildPool(const BuildPool&) = delete;
  BuildPool& operator=(const BuildPool&) = delete;

  uint32_t requested() const { return requested_; }
  uint32_t threads() const { return uint32_t(threads_.size()) + 1; }  // the caller's included
  // Runs stage s = 0, 1, ... over items [0, items[s]) on all threads, each stage after the
  // last; returns when every thread is done with the last one.
  void run(std::span<const uint32_t> items, StageJob& job);

 private:
  struct StageDone {  // the barrier's completion: once per stage, when every thread arrived
    BuildPool* pool;
    void operator()() noexcept;
  };
  void work(uint32_t id);
  void loop(uint32_t id);

  uint32_t requested_ = 1;
  std::vector<std::thread> threads_;
  std::unique_ptr<std::barrier<StageDone>> sync_;

  std::mutex mutex_;
  std::condition_variable wake_;
  uint64_t generation_ = 0;  // bumped by run(); a thread works once per generation
  bool stop_ = false;

  // The run in flight (set by run() before it wakes the threads).
  std::span<const uint32_t> items_;
  StageJob* job_ = nullptr;
  uint32_t stage_ = 0;  // the stage the completion closes next
  std::atomic<uint32_t> next_{0};
  std::chrono::steady_clock::time_point stage_start_;
};

}  // namespace breakwave
