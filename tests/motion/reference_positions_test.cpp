// World positions against ../shared/data/reference: every joint and end site
// at every listed frame, computed by an independent implementation.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dyncomic/motion/load.h"

#include "support/motion_files.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

std::filesystem::path find_source(const std::string& name) {
  for (const auto& path : testing::shared_bvh_files())
    if (path.filename() == name) return path;
  return {};
}

TEST(ReferencePositions, MatchEveryReferenceFileWithinATenThousandthOfBodyHeight) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto dir = testing::shared_data_dir() / "reference";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().filename().string());
    ++files;
    const auto reference = nlohmann::json::parse(std::ifstream(entry.path()));
    const auto source = find_source(reference["source"]);
    ASSERT_FALSE(source.empty());
    const Poses poses = testing::load_poses(source, testing::file_space());
    const double height = testing::load_poses(source).body_height;
    ASSERT_EQ(reference["joints"].size(), static_cast<std::size_t>(poses.joint_count()));
    for (int j = 0; j < poses.joint_count(); ++j)
      EXPECT_EQ(reference["joints"][j].get<std::string>(), poses.joint_names[j]);
    EXPECT_EQ(reference["frame_count"].get<int>(), poses.frame_count);
    double worst = 0;
    for (std::size_t i = 0; i < reference["frames"].size(); ++i) {
      const int frame = reference["frames"][i];
      for (int j = 0; j < poses.joint_count(); ++j) {
        const auto& p = reference["positions"][i][j];
        worst = std::max(worst, (poses.at(frame, j) - Eigen::Vector3d(p[0], p[1], p[2])).norm());
      }
    }
    EXPECT_LT(worst, 1e-4 * height);
  }
  EXPECT_EQ(files, 8);
}

}  // namespace
}  // namespace dyncomic
