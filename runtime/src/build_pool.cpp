// BuildPool: persistent threads that run the stages of a plan (build_pool.hpp).
#include "build_pool.hpp"

#include <algorithm>
#include <chrono>
#include <system_error>

namespace breakwave {

BuildPool::BuildPool(uint32_t threads) : requested_(threads) {
  // Everything that may throw comes before the first thread starts.
  threads_.reserve(threads);
  sync_ = std::make_unique<std::barrier<StageDone>>(std::ptrdiff_t(threads), StageDone{this});
  for (uint32_t i = 1; i < threads; ++i) {
    try {
      threads_.emplace_back(&BuildPool::loop, this, i);
    } catch (const std::system_error&) {
      // Fewer threads than asked: the missing ones leave the barrier, the rest do the work.
      for (uint32_t j = i; j < threads; ++j) sync_->arrive_and_drop();
      break;
    }
  }
}

BuildPool::~BuildPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void BuildPool::StageDone::operator()() noexcept {
  BuildPool& p = *pool;
  const auto now = std::chrono::steady_clock::now();
  p.job_->stage_done(p.stage_,
                     std::chrono::duration<double, std::milli>(now - p.stage_start_).count());
  p.stage_start_ = now;
  ++p.stage_;
  p.next_.store(0);
}

void BuildPool::work(uint32_t id) {
  StageJob& job = *job_;
  const uint32_t n = threads();
  // Every thread counts the stages itself: after the last barrier it reads no shared state, as
  // the caller may already be setting up the next run or have returned (the items live on
  // its stack), so the stage count is read once, before the first barrier.
  const std::span<const uint32_t> items = items_;
  const uint32_t stages = uint32_t(items.size());
  for (uint32_t stage = 0; stage < stages; ++stage) {
    const uint32_t count = items[stage], chunk = std::max<uint32_t>(1, count / (4 * n));
    for (uint32_t b; (b = next_.fetch_add(chunk)) < count;)
      job.run(stage, b, std::min(count, b + chunk), id);
    sync_->arrive_and_wait();
  }
}

void BuildPool::loop(uint32_t id) {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    work(id);
  }
}

void BuildPool::run(std::span<const uint32_t> items, StageJob& job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    items_ = items;
    job_ = &job;
    stage_ = 0;
    next_.store(0);
    stage_start_ = std::chrono::steady_clock::now();
    ++generation_;
  }
  wake_.notify_all();
  work(0);  // returns after the last stage's barrier: every thread is done with this run
}

}  // namespace breakwave
