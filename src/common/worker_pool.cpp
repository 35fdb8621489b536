#include "dyncomic/common/worker_pool.h"

#include <string>

#include "dyncomic/common/error.h"

namespace dyncomic {

int default_thread_count() {
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : static_cast<int>(cores);
}

int resolve_thread_count(int threads, const char* field) {
  if (threads < 0)
    throw RequestError(field, std::to_string(threads),
                       "a thread count is 0 (one per core) or more");
  return threads == 0 ? default_thread_count() : threads;
}

WorkerPool::WorkerPool(int threads) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  workers_.clear();  // joins
}

// Takes the next index until none is left; the mutex is held on entry and exit.
void WorkerPool::take_tasks() {
  while (next_ < count_) {
    const int index = next_++;
    mutex_.unlock();
    std::exception_ptr error;
    try {
      (*task_)(index);
    } catch (...) {
      error = std::current_exception();
    }
    mutex_.lock();
    if (error) errors_[static_cast<std::size_t>(index)] = error;
  }
}

void WorkerPool::work() {
  std::uint64_t seen = 0;
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
    if (stopping_) return;
    seen = generation_;
    ++running_;
    take_tasks();
    if (--running_ == 0) done_.notify_all();
  }
}

void WorkerPool::run(int count, const std::function<void(int)>& task) {
  if (count <= 0) return;
  std::unique_lock lock(mutex_);
  task_ = &task;
  count_ = count;
  next_ = 0;
  errors_.assign(static_cast<std::size_t>(count), nullptr);
  if (!workers_.empty() && count > 1) {
    ++generation_;
    wake_.notify_all();
  }
  take_tasks();
  // Every index is taken; wait for the workers still running theirs.
  done_.wait(lock, [&] { return running_ == 0; });
  task_ = nullptr;
  count_ = 0;
  for (const std::exception_ptr& error : errors_)
    if (error) std::rethrow_exception(error);
}

}  // namespace dyncomic
