// A persistent pool of worker threads for one renderer: created once, reused frame after frame
// (no thread created per frame). run(job) calls job(w) once for every worker w in [0, size()),
// worker 0 being the calling thread, and returns when all have returned. Each worker thread runs
// with FTZ+DAZ set (docs/design.md floating-point mode) for its whole life; the caller's thread sets
// them for the duration of its share and restores its own MXCSR on return.
//
// With an Executor (include/specula/renderer.h) the pool starts no thread: run() submits
// concurrency - 1 tasks to it and waits until each has returned.
//
// Not reentrant: one run() at a time (the renderer's busy flag guarantees it). The job must not
// throw (the renderer catches inside it).
//
// A frame runs several jobs back to back (vertex pass, snapping, setup, bins, tiles) with short
// serial steps between them, so waking a sleeping thread for each (a futex wake and a reschedule,
// tens of microseconds on a VM) would cost a fixed amount per job. Workers therefore poll for the
// next job, yielding the CPU, for kSpin after each one before they sleep on the condition
// variable; the caller polls for their end the same way.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "specula/renderer.h"

namespace specula {

// The CPUs this process may run on (sched_getaffinity: a taskset or cgroup limit counts, unlike
// std::thread::hardware_concurrency), in [1, 1024]: the default thread count.
int usable_cpus();

class WorkerPool {
 public:
  // `size` workers in all, the calling thread included (size - 1 threads are started); >= 1.
  explicit WorkerPool(int size);
  explicit WorkerPool(Executor executor);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return size_; }
  // Runs job(w) on every worker, w = 0 on the caller. `job` (any callable taking the worker
  // index) is only referenced during the call, never copied: no allocation.
  template <class Job>
  void run(const Job& job) {
    run_erased({&job, [](const void* j, int w) { (*static_cast<const Job*>(j))(w); }});
  }

 private:
  struct JobRef {
    const void* job;
    void (*call)(const void* job, int worker);
    void operator()(int worker) const { call(job, worker); }
  };
  void run_erased(JobRef job);
  void thread_main(int worker);
  void run_on_executor(JobRef job);

  static constexpr std::chrono::microseconds kSpin{200};

  int size_ = 1;
  std::optional<Executor> executor_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  JobRef job_{nullptr, nullptr};  // written before generation_ is bumped (release)
  std::atomic<uint64_t> generation_{0};  // bumped per run(); a thread runs the job once per generation
  std::atomic<int> running_{0};          // threads still inside the current job
  std::atomic<bool> stopping_{false};
};

}  // namespace specula
