// The renderer's persistent worker threads (see renderer/worker_pool.h).
#include "renderer/worker_pool.h"

#include "shading/lanes.h"

namespace specula {

WorkerPool::WorkerPool(int size) {
  threads_.reserve(size > 1 ? size - 1 : 0);
  for (int w = 1; w < size; ++w) threads_.emplace_back([this, w] { thread_main(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::run(const std::function<void(int)>& job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    running_ = static_cast<int>(threads_.size());
    ++generation_;
  }
  start_.notify_all();
  {
    ScopedFlushDenormals ftz;  // the caller's MXCSR comes back when this scope ends
    job(0);
  }
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return running_ == 0; });
  job_ = nullptr;
}

void WorkerPool::thread_main(int worker) {
  ScopedFlushDenormals ftz;
  uint64_t seen = 0;
  for (;;) {
    const std::function<void(int)>* job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      job = job_;
    }
    (*job)(worker);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--running_ == 0) done_.notify_one();
    }
  }
}

}  // namespace specula
