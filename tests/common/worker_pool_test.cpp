#include "dyncomic/common/worker_pool.h"

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"

namespace dyncomic {
namespace {

TEST(WorkerPool, RunsEveryTaskOnceForAnyThreadCount) {
  for (int threads : {1, 2, 4}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.thread_count(), threads);
    for (int round = 0; round < 50; ++round) {
      std::vector<int> calls(37, 0);
      pool.run(37, [&](int i) { ++calls[i]; });
      for (int c : calls) ASSERT_EQ(c, 1) << threads;
    }
    pool.run(0, [](int) { FAIL(); });
  }
}

TEST(WorkerPool, ASingleThreadRunsOnTheCaller) {
  WorkerPool pool(1);
  const auto caller = std::this_thread::get_id();
  pool.run(5, [&](int) { EXPECT_EQ(std::this_thread::get_id(), caller); });
}

TEST(WorkerPool, RethrowsTheLowestIndexAfterEveryTaskRan) {
  WorkerPool pool(3);
  std::atomic<int> ran = 0;
  try {
    pool.run(20, [&](int i) {
      ++ran;
      if (i == 7 || i == 13) throw std::runtime_error(std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "7");
  }
  EXPECT_EQ(ran.load(), 20);
  std::vector<int> calls(4, 0);
  pool.run(4, [&](int i) { ++calls[i]; });  // still usable
  EXPECT_EQ(calls, std::vector<int>(4, 1));
}

TEST(WorkerPool, ThreadCounts) {
  EXPECT_GE(default_thread_count(), 1);
  EXPECT_EQ(resolve_thread_count(0, "threads"), default_thread_count());
  EXPECT_EQ(resolve_thread_count(3, "threads"), 3);
  EXPECT_THROW(resolve_thread_count(-2, "threads"), RequestError);
}

}  // namespace
}  // namespace dyncomic
