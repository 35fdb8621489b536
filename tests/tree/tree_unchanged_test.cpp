// The snapshot tree of every motion of ../shared/data, node for node, against
// digests stored in tests/tree/golden/trees.txt: work on the speed of reading
// and tree building must not change a single tree.
//
// Per node the digest covers the frame range, the children, the key frames,
// the two trajectory joints and the view. Views are directions of the search
// grid (view_grid, §4.3), so a view is written as its grid index when it lies
// within kViewTolerance of a grid direction (and to nine decimals otherwise):
// the digest compares views within that tolerance and stays an exact hash of
// integers, immune to rounding noise. Each motion's digest is FNV-1a (64 bit)
// of that text; the node and leaf counts are stored plainly beside it.
//
// The stored digests change only with a deliberate change of the method, in
// a commit that says so. To write them anew:
//   DYNCOMIC_WRITE_TREE_DIGESTS=tests/tree/golden/trees.txt
//     build/tests/tree/tree_tests --gtest_filter='TreeUnchanged.*'
// On a mismatch the test writes the node-by-node text of every motion it
// built to tree_digests/ in the working folder, to compare with the text of
// the stored build (the same command on the older build).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dyncomic/motion/load.h"
#include "dyncomic/snapshot/body_analysis.h"
#include "dyncomic/snapshot/view_selection.h"
#include "dyncomic/tree/tree_builder.h"
#include "dyncomic/tree/tree_json.h"

#include "support/motion_files.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

// Views within this distance of each other are the same view (the issue's
// "views within 1e-9").
constexpr double kViewTolerance = 1e-9;

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
// Instrumented builds (.ci/check-sanitizers, the thread sanitizer build) are
// some 10-20 times slower: they check every kInstrumentedStride-th motion,
// the whole corpus being the Release suite's.
constexpr int kInstrumentedStride = 8;
#else
constexpr int kInstrumentedStride = 1;
#endif

std::string view_text(const Eigen::Vector3d& view) {
  static const std::vector<Eigen::Vector3d> grid = view_grid();
  for (std::size_t g = 0; g < grid.size(); ++g)
    if ((grid[g] - view).norm() <= kViewTolerance) return "g" + std::to_string(g);
  char text[96];
  std::snprintf(text, sizeof text, "%.9f,%.9f,%.9f", view.x(), view.y(), view.z());
  return text;
}

// The node-by-node text the digest hashes: one line per node.
std::string tree_text(const SnapshotTree& tree, const Poses& poses) {
  std::ostringstream out;
  for (const SnapshotNode& node : tree.nodes) {
    const Snapshot& s = node.snapshot;
    out << s.range.first << ' ' << s.range.last << ' ' << node.children[0] << ' '
        << node.children[1] << " |";
    for (int f : s.key_frames) out << ' ' << f;
    out << " | " << display_joint_name(poses, s.trajectory_joints[0]) << ';'
        << display_joint_name(poses, s.trajectory_joints[1]) << " | " << view_text(s.view_direction)
        << '\n';
  }
  return out.str();
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;                       // FNV-1a 64-bit offset basis
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;  // and prime
  return hash;
}

// "relative/path nodes leaves digest" per line, as stored.
std::string digest_line(const std::string& relative, const SnapshotTree& tree,
                        const std::string& text) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  return relative + ' ' + std::to_string(tree.nodes.size()) + ' ' +
         std::to_string(tree.leaf_count()) + ' ' + hash;
}

std::filesystem::path digest_file() { return testing::test_source_dir() / "tree/golden/trees.txt"; }

std::map<std::string, std::string> stored_digests() {
  std::map<std::string, std::string> stored;
  std::ifstream in(digest_file());
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    stored[line.substr(0, line.find(' '))] = line;
  }
  return stored;
}

// Every motion of the shared data the library reads: the BVH files and the FBX.
std::vector<std::filesystem::path> corpus() {
  std::vector<std::filesystem::path> files = testing::shared_bvh_files();
  const auto fbx = testing::shared_data_dir() / "fbx/huesitos.fbx";
  if (std::filesystem::exists(fbx)) files.push_back(fbx);
  return files;
}

TEST(TreeUnchanged, EveryMotionOfTheSharedDataNodeForNode) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto root = testing::shared_data_dir();
  const std::map<std::string, std::string> stored = stored_digests();
  const char* write_to = std::getenv("DYNCOMIC_WRITE_TREE_DIGESTS");
  ASSERT_TRUE(write_to || !stored.empty()) << "no stored digests in " << digest_file();

  const std::vector<std::filesystem::path> files = corpus();
  ASSERT_GT(files.size(), 100u);
  std::vector<std::string> lines;
  std::map<std::string, std::string> texts;
  int checked = 0, differing = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (!write_to && static_cast<int>(i) % kInstrumentedStride != 0) continue;
    const std::string relative = std::filesystem::relative(files[i], root).generic_string();
    SCOPED_TRACE(relative);
    const Poses poses = testing::load_poses(files[i]);
    const SnapshotTree tree = build_snapshot_tree(poses, analyze_body(poses));
    const std::string text = tree_text(tree, poses);
    const std::string line = digest_line(relative, tree, text);
    lines.push_back(line);
    texts[relative] = text;
    ++checked;
    if (write_to) continue;
    const auto it = stored.find(relative);
    if (it == stored.end()) {
      ADD_FAILURE() << relative << " has no stored digest";
      ++differing;
    } else if (it->second != line) {
      ADD_FAILURE() << "the tree changed: stored '" << it->second << "', now '" << line << "'";
      ++differing;
    }
  }
  if (write_to) {
    std::ofstream out(write_to);
    out << "# The snapshot tree of every motion of ../shared/data: path, nodes, leaves and\n"
           "# the FNV-1a digest of its node-by-node text (tests/tree/tree_unchanged_test.cpp).\n";
    for (const std::string& line : lines) out << line << '\n';
    ASSERT_TRUE(out.good()) << write_to;
    GTEST_SKIP() << "wrote " << lines.size() << " digests to " << write_to;
  }
  if (differing > 0) {
    const std::filesystem::path dir = "tree_digests";
    std::filesystem::create_directories(dir);
    for (const auto& [relative, text] : texts) {
      std::string name = relative;
      for (char& c : name)
        if (c == '/') c = '_';
      std::ofstream(dir / (name + ".txt")) << text;
    }
    ADD_FAILURE() << differing << " of " << checked << " trees differ; their texts are in "
                  << std::filesystem::absolute(dir);
  }
  EXPECT_EQ(kInstrumentedStride == 1 ? stored.size() : 0u,
            kInstrumentedStride == 1 ? lines.size() : 0u)
      << "motions stored and motions found differ";
}

}  // namespace
}  // namespace dyncomic
