#include "dyncomic/explore/explorer_page.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dyncomic/compose/complexity_cuts.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/snapshot/snapshot_builder.h"

#include "explore/unpacked_ints.h"
#include "support/example_tree.h"

namespace dyncomic {
namespace {

using testing::example_tree;

ExplorerRequest request_with_title(std::string title) {
  ExplorerRequest request;
  request.title = std::move(title);
  request.print_command = "dyncomic comic walk_and_wave.bvh";
  request.output_name = "walk";
  request.first_view = cut_by_threshold(example_tree().tree, kDefaultComplexityThreshold);
  return request;
}

// The positions of play["delta"], decoded as the page decodes them.
std::vector<long> decoded_positions(const nlohmann::ordered_json& play) {
  return testing::unpacked_ints(play["delta"].get<std::string>(),
                                play["points"].get<std::size_t>() * 3);
}

ComicTemplate classic() { return load_template("classic", testing::project_data_dirs()); }

TEST(ExplorerPage, ScriptSafeJsonCannotEndTheScriptElement) {
  EXPECT_EQ(script_safe_json(R"({"t":"</script><!--&"})"),
            R"({"t":"\u003c/script\u003e\u003c!--\u0026"})");
  EXPECT_EQ(script_safe_json("\"a\xE2\x80\xA8"
                             "b\xE2\x80\xA9\""),
            "\"a\\u2028b\\u2029\"");
  // What it makes is the same JSON.
  const std::string text = R"({"t":"<b>&</b>"})";
  EXPECT_EQ(nlohmann::json::parse(script_safe_json(text)), nlohmann::json::parse(text));
  EXPECT_EQ(html_escaped(R"x(<img src=x onerror="a('b')">&)x"),
            "&lt;img src=x onerror=&quot;a(&#39;b&#39;)&quot;&gt;&amp;");
}

TEST(ExplorerPage, DataHoldsTheTreeTheOrderOfExpansionsAndTheFirstView) {
  const auto& e = example_tree();
  const ExplorerRequest request = request_with_title("walk");
  const nlohmann::ordered_json data =
      explorer_data(e.tree, e.poses, e.body.body, classic(), request);
  ASSERT_EQ(data["nodes"].size(), e.tree.nodes.size());
  EXPECT_EQ(data["order"].get<std::vector<int>>(), expansion_order(e.tree));
  EXPECT_EQ(data["first_view"].get<std::vector<int>>(), request.first_view.nodes);
  EXPECT_EQ(data["frame_count"], e.tree.frame_count);
  for (std::size_t i = 0; i < e.tree.nodes.size(); ++i) {
    const SnapshotNode& node = e.tree.nodes[i];
    const auto& j = data["nodes"][i];
    EXPECT_EQ(j["f"], node.snapshot.range.first);
    EXPECT_EQ(j["l"], node.snapshot.range.last);
    EXPECT_EQ(j["p"], node.parent);
    EXPECT_EQ(j["c"].is_null(), node.is_leaf());
    EXPECT_GT(j["s"]["w"].get<int>(), 0);
    EXPECT_EQ(j["m"].size(), 8u);
  }
  // Play: positions of every play_stride frame, as differences.
  const auto& play = data["play"];
  const int stride = play_stride(e.poses.frame_time);
  EXPECT_EQ(play["stride"], stride);
  const int samples = (e.poses.frame_count + stride - 1) / stride;
  EXPECT_EQ(play["samples"], samples);
  EXPECT_EQ(decoded_positions(play).size(),
            static_cast<std::size_t>(samples) * play["points"].get<int>() * 3);
}

TEST(ExplorerPage, TheProjectionOfAViewPutsTheKeyPosesWhereTheSceneHasThem) {
  // The page animates the figure with a node's projection (m) of whole
  // picture units of world space; at a key frame it lands on the key pose.
  const auto& e = example_tree();
  const nlohmann::ordered_json data =
      explorer_data(e.tree, e.poses, e.body.body, classic(), request_with_title("walk"));
  const auto& play = data["play"];
  const int points = play["points"], stride = play["stride"];
  const std::vector<long> positions = decoded_positions(play);
  int checked = 0;
  for (const auto& node : data["nodes"]) {
    const auto& pose = node["s"]["s"][0]["k"].back();
    const int frame = pose["f"];
    if (frame % stride != 0) continue;
    const auto& m = node["m"];
    const auto& bone = play["bones"][0];
    const std::size_t at = (frame / stride) * points * 3 + bone[1].get<std::size_t>() * 3;
    const auto X = static_cast<double>(positions[at]);
    const auto Y = static_cast<double>(positions[at + 1]);
    const auto Z = static_cast<double>(positions[at + 2]);
    const double x = m[0].get<double>() * X + m[1].get<double>() * Y + m[2].get<double>() * Z +
                     m[6].get<double>();
    const double y = m[3].get<double>() * X + m[4].get<double>() * Y + m[5].get<double>() * Z +
                     m[7].get<double>();
    // The same bone in the scene: bones are sorted far to near, so find it by
    // its far end (within the rounding of both).
    bool found = false;
    const std::vector<long> b = testing::unpacked_ints(pose["b"].get<std::string>(), 5);
    for (std::size_t i = 0; i + 4 < b.size(); i += 5)
      found = found || (std::abs(static_cast<double>(b[i + 2]) - x) <= 2 &&
                        std::abs(static_cast<double>(b[i + 3]) - y) <= 2);
    EXPECT_TRUE(found) << "node frames " << node["f"] << "-" << node["l"] << ": (" << x << ", " << y
                       << ")";
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(ExplorerPage, AHostileTitleIsTextInThePage) {
  const auto& e = example_tree();
  const std::string hostile =
      "<img src=x onerror=alert(1)></script><script>alert(2)</script>@DATA@";
  const std::string html =
      explorer_html(e.tree, e.poses, e.body.body, classic(), request_with_title(hostile));
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find("alert(2)</script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;img src=x onerror=alert(1)&gt;"), std::string::npos);
  // Exactly the page's own two scripts, none ended early.
  std::size_t scripts = 0;
  for (std::size_t at = html.find("</script>"); at != std::string::npos;
       at = html.find("</script>", at + 1))
    ++scripts;
  EXPECT_EQ(scripts, 2u);
  // No address of anything outside the file.
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));
  EXPECT_EQ(html.find("https://"), std::string::npos);
}

TEST(ExplorerPage, PackedIntsAreTheirDifferencesInBase64) {
  const std::vector<long> values = {0, 5, -3, 70, 70, 1000000, -1000000, 63, 64, -64, -65};
  for (const int lag : {1, 2, 5})
    EXPECT_EQ(testing::unpacked_ints(packed_ints(values, lag), static_cast<std::size_t>(lag)),
              values);
  // Differences from −16 to 15 take one digit, to 511 two.
  const std::vector<long> walk = {100, 101, 103, 102, 104, 110, 115, 120};
  EXPECT_EQ(packed_ints(walk, 1).size(), 9u);
  EXPECT_EQ(packed_ints(walk, 1), "oGCEBEMKK");  // 100 is 200 zigzagged: 8 + 32, then 6
  EXPECT_EQ(packed_ints({}, 3), "");
}

TEST(ExplorerPage, ScenesArePackedQuantisedAndTheSceneKeepsItsPoints) {
  // A node's bones and trajectory points are packed (five and two at a
  // time) and unpack to the scene's coordinates in whole kSceneQuantum
  // units; a trajectory keeps its ends and at most its points.
  const auto& e = example_tree();
  const nlohmann::ordered_json data =
      explorer_data(e.tree, e.poses, e.body.body, classic(), request_with_title("walk"));
  const SnapshotNode& root = e.tree.nodes[static_cast<std::size_t>(e.tree.root)];
  const Scene2D scene = make_scene(e.poses, e.body.body, root.snapshot);
  const auto quantum = [](double v) { return std::lround(v / kSceneQuantum); };
  const auto& s = data["nodes"][static_cast<std::size_t>(e.tree.root)]["s"];
  EXPECT_EQ(s["h"].get<long>(), quantum(scene.size.y()));
  ASSERT_EQ(s["s"].size(), scene.subjects.size());
  const Scene2D::KeyPose& pose = scene.subjects[0].key_poses[0];
  const std::vector<long> bones =
      testing::unpacked_ints(s["s"][0]["k"][0]["b"].get<std::string>(), 5);
  ASSERT_EQ(bones.size(), pose.bones.size() * 5);
  for (std::size_t b = 0; b < pose.bones.size(); ++b) {
    EXPECT_EQ(bones[5 * b], quantum(pose.bones[b].from.x()));
    EXPECT_EQ(bones[5 * b + 3], quantum(pose.bones[b].to.y()));
  }
  ASSERT_FALSE(scene.subjects[0].trajectories.empty());
  const Scene2D::Trajectory& trajectory = scene.subjects[0].trajectories[0];
  const std::vector<long> points =
      testing::unpacked_ints(s["s"][0]["t"][0]["p"].get<std::string>(), 2);
  ASSERT_GE(points.size(), 4u);
  EXPECT_LE(points.size(), trajectory.points.size() * 2);
  EXPECT_EQ(points[0], quantum(trajectory.points.front().x()));
  EXPECT_EQ(points.back(), quantum(trajectory.points.back().y()));
}

TEST(ExplorerPage, PlayIsAtMostThirtyFramesASecond) {
  EXPECT_EQ(play_stride(1.0 / 120), 4);
  EXPECT_EQ(play_stride(1.0 / 30), 1);
  EXPECT_EQ(play_stride(1.0 / 60), 2);
  EXPECT_EQ(play_stride(1.0 / 100), 4);
  EXPECT_EQ(play_stride(0), 1);
}

}  // namespace
}  // namespace dyncomic
