// The tree builder on several threads (TreeOptions::threads): the same tree,
// bit for bit, for every thread count, and trees built on four threads at
// once are those of a serial run. The thread sanitizer build (.ci/check-tsan)
// runs these to find data races in the parallel stages.
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/snapshot/body_analysis.h"
#include "dyncomic/tree/tree_builder.h"
#include "dyncomic/tree/tree_json.h"

#include "support/motion_files.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

// Every field of every node, complexities and aspects to the last bit
// (the JSON writes doubles round-trip exactly).
std::string tree_json(const Poses& poses, int threads) {
  TreeOptions options;
  options.threads = threads;
  return snapshot_tree_json(build_snapshot_tree(poses, analyze_body(poses), options), poses, {});
}

// A short real clip and a longer one (cmu-131/131_03: 1,102 frames, some 40
// leaves), or the shipped example without the shared data.
std::vector<Poses> motions() {
  std::vector<Poses> result;
  result.push_back(testing::load_poses(testing::example_motion()));
  const auto root = testing::shared_data_dir();
  if (!root.empty()) {
    result.push_back(testing::load_poses(root / "bandai-1/data/dataset-1_walk_normal_001.bvh"));
    result.push_back(testing::load_poses(root / "cmu-131/131_03.bvh"));
  }
  return result;
}

TEST(TreeThreads, TheSameTreeForEveryThreadCount) {
  for (const Poses& poses : motions()) {
    SCOPED_TRACE(poses.source);
    const std::string serial = tree_json(poses, 1);
    for (int threads : {2, 3, 8, 0}) EXPECT_EQ(tree_json(poses, threads), serial) << threads;
  }
}

TEST(TreeThreads, FourTreesOnFourThreadsAreThoseOfASerialRun) {
  const std::vector<Poses> all = motions();
  std::vector<std::string> serial;
  for (const Poses& poses : all) serial.push_back(tree_json(poses, 1));
  // Four threads at once, each building every motion's tree on a pool of
  // its own (2 threads), one of them starting from another motion.
  std::vector<std::vector<std::string>> built(4);
  {
    std::vector<std::jthread> threads;
    for (int t = 0; t < 4; ++t) {
      threads.emplace_back([&, t] {
        for (std::size_t k = 0; k < all.size(); ++k) {
          const std::size_t m = (k + static_cast<std::size_t>(t)) % all.size();
          built[t].resize(all.size());
          built[t][m] = tree_json(all[m], 2);
        }
      });
    }
  }
  for (int t = 0; t < 4; ++t)
    for (std::size_t m = 0; m < all.size(); ++m) EXPECT_EQ(built[t][m], serial[m]) << t << ' ' << m;
}

TEST(TreeThreads, ANegativeThreadCountIsARequestError) {
  const Poses poses = testing::load_poses(testing::example_motion());
  TreeOptions options;
  options.threads = -1;
  try {
    build_snapshot_tree(poses, analyze_body(poses), options);
    FAIL() << "no error";
  } catch (const RequestError& error) {
    EXPECT_EQ(error.field(), "threads");
  }
}

}  // namespace
}  // namespace dyncomic
