// A persistent pool of worker threads for one renderer: created once, reused frame after frame
// (no thread created per frame). run(job) calls job(w) once for every worker w in [0, size()),
// worker 0 being the calling thread, and returns when all have returned. Each worker thread runs
// with FTZ+DAZ set (DESIGN.md floating-point mode) for its whole life; the caller's thread sets
// them for the duration of its share and restores its own MXCSR on return.
//
// Not reentrant: one run() at a time (the renderer's busy flag guarantees it). The job must not
// throw (the renderer catches inside it).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace specula {

class WorkerPool {
 public:
  // `size` workers in all, the calling thread included (size - 1 threads are started); >= 1.
  explicit WorkerPool(int size);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(threads_.size()) + 1; }
  // Runs job(w) on every worker, w = 0 on the caller. `job` is only referenced during the call.
  void run(const std::function<void(int worker)>& job);

 private:
  void thread_main(int worker);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* job_ = nullptr;
  uint64_t generation_ = 0;  // bumped per run(); a thread runs the job once per generation
  int running_ = 0;          // threads still inside the current job
  bool stopping_ = false;
};

}  // namespace specula
