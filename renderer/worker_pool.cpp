// The renderer's persistent worker threads (see renderer/worker_pool.h).
#include "renderer/worker_pool.h"

#include <sched.h>

#include <algorithm>
#include <atomic>

#include "shading/lanes.h"

namespace specula {

int usable_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  int n = 0;
  if (sched_getaffinity(0, sizeof set, &set) == 0) n = CPU_COUNT(&set);
  if (n < 1) n = static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(n, 1, 1024);
}

WorkerPool::WorkerPool(int size) : size_(size < 1 ? 1 : size) {
  threads_.reserve(size > 1 ? size - 1 : 0);
  for (int w = 1; w < size; ++w) threads_.emplace_back([this, w] { thread_main(w); });
}

WorkerPool::WorkerPool(Executor executor)
    : size_(executor.concurrency < 1 ? 1 : executor.concurrency), executor_(std::move(executor)) {}

namespace {

// Polls `ready` for up to `limit`, yielding the CPU between polls (a worker may share its CPU
// with the thread it waits for); whether it became true.
template <class Ready>
bool poll_for(const Ready& ready, std::chrono::microseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!ready()) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::yield();
  }
  return true;
}

}  // namespace

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_.store(true);
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::run_erased(JobRef job) {
  if (executor_) return run_on_executor(job);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    running_.store(static_cast<int>(threads_.size()));
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_.notify_all();
  {
    ScopedFlushDenormals ftz;  // the caller's MXCSR comes back when this scope ends
    job(0);
  }
  const auto finished = [this] { return running_.load(std::memory_order_acquire) == 0; };
  if (!poll_for(finished, kSpin)) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, finished);
  }
  job_ = {nullptr, nullptr};
}

void WorkerPool::thread_main(int worker) {
  ScopedFlushDenormals ftz;
  uint64_t seen = 0;
  for (;;) {
    const auto started = [&] {
      return stopping_.load(std::memory_order_acquire) ||
             generation_.load(std::memory_order_acquire) != seen;
    };
    if (!poll_for(started, kSpin)) {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, started);
    }
    if (stopping_.load()) return;
    seen = generation_.load(std::memory_order_acquire);
    const JobRef job = job_;  // published before the generation it was read after
    job(worker);
    // The last one out wakes the caller if it sleeps; under the mutex, so that the wake cannot
    // fall between the caller's check and its wait.
    if (running_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace specula

namespace specula {

void WorkerPool::run_on_executor(JobRef job) {
  // Each task takes the next worker index; the caller is worker 0. A task captures one pointer,
  // which std::function stores without allocating.
  struct Shared {
    WorkerPool* pool;
    JobRef job;
    std::atomic<int> next_worker{1};
    int pending;
  } shared{this, job, {1}, size_ - 1};  // {} would value-initialise next_worker to 0
  Shared* sp = &shared;
  for (int i = 1; i < size_; ++i) {
    executor_->submit([sp] {
      const int w = sp->next_worker.fetch_add(1);
      {
        ScopedFlushDenormals ftz;
        sp->job(w);
      }
      std::lock_guard<std::mutex> lock(sp->pool->mutex_);
      if (--sp->pending == 0) sp->pool->done_.notify_one();
    });
  }
  int& pending = shared.pending;
  {
    ScopedFlushDenormals ftz;
    job(0);
  }
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return pending == 0; });
}

}  // namespace specula
