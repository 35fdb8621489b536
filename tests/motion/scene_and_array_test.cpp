// The readers of formats other than BVH, on hand-made fixtures and the real
// binary FBX of ../shared/data: Assimp scenes, .npy/.npz arrays with their
// skeletons, poses JSON; and the malformed corpus of those formats.
#include <array>
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/assimp_reader.h"
#include "dyncomic/motion/load.h"
#include "dyncomic/motion/npy_reader.h"
#include "dyncomic/motion/skeleton_presets.h"

#include "motion/format_fixtures.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;
using testing::chain_positions;
using testing::npy_bytes;
using testing::write_bytes;

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("dyncomic-motion-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

LoadOptions file_space() {
  LoadOptions options;
  options.space = PoseSpace::kFile;
  return options;
}

TEST(SceneReader, SamplesASkeletonOnlyGltfAtItsKeyRate) {
  const TempDir dir("gltf");
  const auto path = testing::write_gltf(dir.path(), "walk");
  const Poses poses = load_motion(path.string(), file_space()).poses;
  ASSERT_EQ(poses.joint_count(), 3);
  EXPECT_EQ(poses.joint_names, (std::vector<std::string>{"Hips", "Spine", "Head"}));
  EXPECT_EQ(poses.parents, (std::vector<int>{-1, 0, 1}));
  // Head is a leaf no channel moves: it ends the Spine bone, as an End Site.
  EXPECT_EQ(poses.is_end_site, (std::vector<std::uint8_t>{0, 0, 1}));
  ASSERT_EQ(poses.frame_count, 3);  // keys at 0, 0.5, 1 s
  EXPECT_NEAR(poses.frame_time, 0.5, 1e-6);
  for (int f = 0; f < 3; ++f) {
    SCOPED_TRACE(f);
    EXPECT_TRUE(poses.at(f, 0).isApprox(Eigen::Vector3d(f, 1, 0), 1e-6));
    EXPECT_TRUE(poses.at(f, 1).isApprox(Eigen::Vector3d(f, 1.5, 0), 1e-6));
    // Spine turns 90° about z per key: the head swings from above to the left to below.
    const double angle = f * M_PI / 2;
    const Eigen::Vector3d head(f - 0.3 * std::sin(angle), 1.5 + 0.3 * std::cos(angle), 0);
    EXPECT_LT((poses.at(f, 2) - head).norm(), 1e-6) << poses.at(f, 2).transpose();
  }
}

// An FBX holds rotations as Euler angles; at gimbal lock (Y = ±90°) and next
// to it they are read as written: every key gives the hand where the angles,
// composed in double, put it (Assimp's FBX importer turns them into float
// quaternions, a few 1e-7 of the bone).
TEST(SceneReader, ReadsFbxEulerAnglesAtGimbalLockAsWritten) {
  const TempDir dir("fbx-lock");
  const std::array<std::array<double, 3>, 3> euler{{{30, 90, 0}, {0, -90, 45}, {-40, 89.99, 20}}};
  const auto path = testing::write_ascii_fbx(dir.path(), "lock", euler);
  const Poses poses = load_motion(path.string(), file_space()).poses;
  ASSERT_EQ(poses.joint_names, (std::vector<std::string>{"arm", "hand"}));
  ASSERT_EQ(poses.frame_count, 3);
  EXPECT_DOUBLE_EQ(poses.frame_time, 1.0);
  for (int f = 0; f < 3; ++f) {
    SCOPED_TRACE(f);
    const auto radians = [&](int axis) { return euler[f][axis] * M_PI / 180; };
    const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(radians(2), Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(radians(1), Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(radians(0), Eigen::Vector3d::UnitX()))
                                         .toRotationMatrix();
    const Eigen::Vector3d arm(1, 2, 3);
    EXPECT_LT((poses.at(f, 0) - arm).norm(), 1e-9);
    EXPECT_LT((poses.at(f, 1) - (arm + rotation * Eigen::Vector3d(10, 0, 0))).norm(), 1e-5)
        << poses.at(f, 1).transpose();
  }
}

TEST(SceneReader, ResamplesAtTheFrameRateAsked) {
  const TempDir dir("gltf-fps");
  const auto path = testing::write_gltf(dir.path(), "walk");
  LoadOptions options = file_space();
  options.fps = 4;
  const Poses poses = load_motion(path.string(), options).poses;
  ASSERT_EQ(poses.frame_count, 5);
  EXPECT_DOUBLE_EQ(poses.frame_time, 0.25);
  EXPECT_TRUE(poses.at(1, 0).isApprox(Eigen::Vector3d(0.5, 1, 0), 1e-6));  // between keys
}

TEST(SceneReader, PicksAnAnimationByNameOrIndexAndListsThem) {
  const TempDir dir("gltf-two");
  const auto path = testing::write_gltf(dir.path(), "two", true, true);
  const MotionSummary summary = describe_motion(path.string());
  EXPECT_EQ(summary.format, "glTF 2.0");
  EXPECT_TRUE(summary.reader.starts_with("Assimp 5.")) << summary.reader;
  EXPECT_EQ(summary.animations, (std::vector<std::string>{"Walk", "Idle"}));
  EXPECT_EQ(summary.animation_index, 0);
  for (const std::string& request : {std::string("Idle"), std::string("1")}) {
    LoadOptions options = file_space();
    options.animation = request;
    const Poses poses = load_motion(path.string(), options).poses;
    EXPECT_TRUE(poses.at(0, 0).isApprox(Eigen::Vector3d(5, 1, 0), 1e-6)) << request;
  }
  LoadOptions missing;
  missing.animation = "Run";
  try {
    load_motion(path.string(), missing);
    ADD_FAILURE() << "no error";
  } catch (const RequestError& error) {
    EXPECT_EQ(error.field(), "animation");
    EXPECT_EQ(error.message(), "the file holds 2 animations: 0 'Walk', 1 'Idle'");
  }
}

TEST(SceneReader, RefusesAnImportOverItsByteBudget) {
  const TempDir dir("gltf-budget");
  const auto path = testing::write_gltf(dir.path(), "walk");
  SceneReadOptions options;
  options.max_file_bytes = 1000;  // the .gltf fits, its buffer does not
  try {
    read_scene_file(path.string(), options);
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_TRUE(error.message().starts_with("the import would open more than the 1000 bytes"))
        << error.message();
  }
}

TEST(SceneReader, RefusesAnImportPastItsDeadline) {
  const TempDir dir("gltf-deadline");
  const auto path = testing::write_gltf(dir.path(), "walk");
  SceneReadOptions options;
  options.time_limit = std::chrono::milliseconds(-1);
  try {
    read_scene_file(path.string(), options);
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.message(), "the import took longer than the -1 ms allowed");
  }
}

TEST(SceneReader, ReadsASkeletonOnlyCollada) {
  const TempDir dir("collada");
  const auto path = testing::write_collada(dir.path(), "walk");
  const MotionSummary summary = describe_motion(path.string());
  EXPECT_EQ(summary.format, "Collada");
  EXPECT_EQ(summary.animations, (std::vector<std::string>{"Walk"}));
  EXPECT_EQ(summary.frame_count, 4);
  EXPECT_NEAR(summary.frame_time, 0.5, 1e-9);
  LoadOptions file_space;
  file_space.space = PoseSpace::kFile;
  const Poses poses = load_motion(path.string(), file_space).poses;
  ASSERT_EQ(poses.frame_count, 4);
  const auto joint = [&](const std::string& name) {
    const auto it = std::find(poses.joint_names.begin(), poses.joint_names.end(), name);
    EXPECT_NE(it, poses.joint_names.end()) << name;
    return static_cast<int>(it - poses.joint_names.begin());
  };
  // Frame 3: Hips at x = 1.5; Spine's 90° turn about z points Head along -x.
  const auto at = [&](int frame, const std::string& name) { return poses.at(frame, joint(name)); };
  EXPECT_LT((at(3, "Hips") - Eigen::Vector3d(1.5, 1.0, 0)).norm(), 1e-6);
  EXPECT_LT((at(3, "Head") - Eigen::Vector3d(1.1, 1.3, 0)).norm(), 1e-6);
  EXPECT_LT((at(0, "LeftLeg") - Eigen::Vector3d(0.1, 0.1, 0)).norm(), 1e-6);
}

TEST(SceneReader, ReadsARealBinaryFbxRig) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto path = testing::shared_data_dir() / "fbx" / "huesitos.fbx";
  const MotionSummary summary = describe_motion(path.string());
  EXPECT_EQ(summary.format, "FBX");
  EXPECT_EQ(summary.animations, (std::vector<std::string>{"Armature|Action"}));
  // Nine bones and the armature they hang from, two "_end" leaves; the
  // mesh, camera and lamp are no part of it.
  EXPECT_EQ(summary.joints, 10);
  EXPECT_EQ(summary.end_sites, 2);
  EXPECT_EQ(summary.frame_count, 40);
  EXPECT_NEAR(summary.frame_time, 0.04, 1e-9);
  const Poses poses = load_motion(path.string()).poses;
  EXPECT_EQ(poses.frame_count, 40);
  for (const auto& p : poses.positions) EXPECT_TRUE(p.allFinite());
}

TEST(ArrayReader, ReadsFloat32AndFloat64Arrays) {
  const std::vector<double> values = chain_positions(5);
  for (const char* descr : {"<f4", "<f8"}) {
    SCOPED_TRACE(descr);
    std::vector<std::string> warnings;
    const JointArray array = read_npy(npy_bytes("(5, 3, 3)", values, descr), "a.npy", &warnings);
    EXPECT_EQ(array.frames, 5u);
    EXPECT_EQ(array.joints, 3u);
    ASSERT_EQ(array.values.size(), values.size());
    for (std::size_t i = 0; i < values.size(); ++i) EXPECT_NEAR(array.values[i], values[i], 1e-6);
    EXPECT_TRUE(warnings.empty());
  }
  std::vector<std::string> warnings;
  read_npy(npy_bytes("(5, 3, 3)", values) + "xx", "extra.npy", &warnings);
  EXPECT_EQ(warnings, (std::vector<std::string>{"extra.npy: warning: 2 bytes after the array are "
                                                "ignored"}));
}

TEST(ArrayReader, ReadsTheArrayAnNpzNamesOrItsFirstPositions) {
  const TempDir dir("npz");
  const auto path = dir.path() / "motions.npz";
  testing::write_npz(path, {{"labels.npy", npy_bytes("(2,)", {1, 2})},
                            {"walk.npy", npy_bytes("(4, 3, 3)", chain_positions(4))},
                            {"run.npy", npy_bytes("(6, 3, 3)", chain_positions(6))}});
  EXPECT_EQ(read_npz_file(path.string()).name, "walk");
  EXPECT_EQ(read_npz_file(path.string(), "run").frames, 6u);
  EXPECT_EQ(read_npz_file(path.string(), "run.npy").frames, 6u);
  try {
    read_npz_file(path.string(), "jump");
    ADD_FAILURE() << "no error";
  } catch (const RequestError& error) {
    EXPECT_EQ(error.field(), "array");
    EXPECT_NE(error.message().find("(it holds: labels, walk, run)"), std::string::npos);
  }
}

TEST(ArrayReader, BuiltInSkeletonsAreTreesOfTheirDatasets) {
  for (const char* name : {"humanml3d", "kit", "smpl24"}) {
    SCOPED_TRACE(name);
    const auto skeleton = builtin_skeleton(name);
    ASSERT_TRUE(skeleton);
    EXPECT_EQ(check_parents(skeleton->parents, skeleton->joints), "");
    EXPECT_EQ(skeleton->parents[0], -1);
    EXPECT_NE(std::find(skeleton->joints.begin(), skeleton->joints.end(), "head"),
              skeleton->joints.end());
  }
  EXPECT_EQ(builtin_skeleton("HumanML3D")->joints.size(), 22u);
  EXPECT_EQ(builtin_skeleton("humanml3d")->fps, 20.0);
  EXPECT_EQ(builtin_skeleton("kit")->joints.size(), 21u);
  EXPECT_EQ(builtin_skeleton("smpl24")->joints.size(), 24u);
  EXPECT_FALSE(builtin_skeleton("smpl24")->fps);
}

TEST(ArrayReader, ASkeletonFileMayListParentsAfterChildren) {
  const TempDir dir("skeleton");
  write_bytes(
      dir.path() / "tip_first.json",
      R"({"joints": ["tip", "root", "middle"], "parents": [2, -1, 1], "fps": 10, "up": "y"})");
  // Frame f: tip at (f, 2, 0), root at (f, 0, 0), middle at (f, 1, 0).
  std::vector<double> values;
  for (int f = 0; f < 3; ++f)
    for (double y : {2.0, 0.0, 1.0}) values.insert(values.end(), {double(f), y, 0.0});
  write_bytes(dir.path() / "chain.npy", npy_bytes("(3, 3, 3)", values));
  LoadOptions options = file_space();
  options.skeleton = (dir.path() / "tip_first.json").string();
  const LoadedMotion loaded = load_motion((dir.path() / "chain.npy").string(), options);
  const Poses& poses = loaded.poses;
  // Depth first from the root, as Poses requires.
  EXPECT_EQ(poses.joint_names, (std::vector<std::string>{"root", "middle", "tip"}));
  EXPECT_EQ(poses.parents, (std::vector<int>{-1, 0, 1}));
  EXPECT_DOUBLE_EQ(poses.frame_time, 0.1);
  EXPECT_TRUE(poses.at(2, 2).isApprox(Eigen::Vector3d(2, 2, 0)));
  EXPECT_EQ(poses.is_bone, (std::vector<std::uint8_t>{0, 1, 1}));
}

TEST(ArrayReader, AFrameRateIsNeededFromSomewhere) {
  const TempDir dir("fps");
  write_bytes(dir.path() / "body.npy", npy_bytes("(2, 24, 3)", std::vector<double>(144, 0.5)));
  LoadOptions options;
  options.skeleton = "smpl24";
  try {
    load_motion((dir.path() / "body.npy").string(), options);
    ADD_FAILURE() << "no error";
  } catch (const RequestError& error) {
    EXPECT_EQ(error.field(), "fps");
  }
  options.fps = 30;
  EXPECT_NO_THROW(load_motion((dir.path() / "body.npy").string(), options));
  options.skeleton = "kit";  // 21 joints
  try {
    load_motion((dir.path() / "body.npy").string(), options);
    ADD_FAILURE() << "no error";
  } catch (const RequestError& error) {
    EXPECT_EQ(error.field(), "skeleton");
    EXPECT_NE(error.message().find("holds 24 joints per frame, the skeleton 21"),
              std::string::npos);
  }
}

TEST(FormatCorpus, EachMalformedCaseThrowsItsInputError) {
  const TempDir dir("corpus");
  const auto cases = testing::format_malformed_cases(dir.path());
  EXPECT_GE(cases.size(), 20u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    LoadOptions options;
    for (std::size_t i = 0; i + 1 < c.options.size(); i += 2) {
      if (c.options[i] == "--skeleton") options.skeleton = c.options[i + 1];
      if (c.options[i] == "--fps") options.fps = std::stod(c.options[i + 1]);
    }
    const fs::path named = c.error_in.empty() ? dir.path() / c.file : dir.path() / c.error_in;
    try {
      load_motion((dir.path() / c.file).string(), options);
      ADD_FAILURE() << "no error";
    } catch (const InputError& error) {
      EXPECT_EQ(std::string(error.what()), named.string() + c.where + ": " + c.message);
    }
  }
}

}  // namespace
}  // namespace dyncomic
