// A small fixed set of threads for the independent parts of one job (the
// tree's leaf snapshots and candidate merges): results land in slots the
// caller owns and are reduced by the caller in a fixed order, so what is
// computed never depends on the number of threads.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace dyncomic {

// The number of threads a job uses when asked for 0: one per core
// (std::thread::hardware_concurrency), at least 1.
int default_thread_count();

// threads itself when ≥ 1, default_thread_count() for 0; RequestError
// naming `field` below 0.
int resolve_thread_count(int threads, const char* field);

class WorkerPool {
 public:
  // `threads` ≥ 1 threads in all, the calling thread being one of them: a
  // pool of 1 starts none and runs every task on the caller.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int thread_count() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls task(i) once for every i in [0, count), on any of the threads,
  // and returns when all have returned. Tasks taken in index order, so
  // put the longest first. If tasks throw, rethrows the exception of the
  // lowest index (the one a serial run would have met first) after all
  // have finished. Not reentrant: a task must not call run.
  void run(int count, const std::function<void(int)>& task);

 private:
  void work();
  void take_tasks();

  std::vector<std::jthread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* task_ = nullptr;
  int count_ = 0, next_ = 0, running_ = 0;
  std::uint64_t generation_ = 0;
  bool stopping_ = false;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace dyncomic
