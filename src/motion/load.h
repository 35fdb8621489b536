// The one way into the pipeline: a motion file → the poses the method needs.
//
// Every caller (the command line, the tests, the benchmarks, programs built
// on the library) reads motions through here, so the chain read → forward
// kinematics → normalisation → frame selection is written once. Formats are
// told apart by the file's extension (or LoadOptions::format):
//   .bvh (our reader), .fbx .gltf .glb .dae (Assimp), .npy .npz (joint-position
//   arrays, with a skeleton), .json (what `dyncomic poses --format json` writes).
// docs/motion.md tables what each reads and ignores.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dyncomic/common/frame_range.h"
#include "dyncomic/motion/motion_format.h"
#include "dyncomic/motion/poses.h"

namespace dyncomic {

// Which positions a load returns.
enum class PoseSpace : std::uint8_t {
  // y-up, body height measured (Poses::y_up): what snapshot/, tree/ and the
  // stages after them require.
  kNormalized,
  // The file's own axes and units, as forward kinematics gives them.
  kFile,
};

struct LoadOptions {
  // The file's up axis; nullopt: detected from the animated body
  // (normalize.h). Ignored for PoseSpace::kFile.
  std::optional<UpAxis> up;
  // Only these frames of the file (0-based, inclusive; each side optional:
  // nullopt means the first or the last frame). The up axis and body height
  // are still judged on the whole motion, so a part is seen the way the
  // whole is. Poses::first_source_frame says where the part starts.
  std::optional<int> first_frame, last_frame;
  PoseSpace space = PoseSpace::kNormalized;

  // The file's format; kAuto: from its extension (motion_format.h).
  MotionFormat format = MotionFormat::kAuto;
  // Frames per second: replaces a BVH's Frame Time (and makes a file whose
  // Frame Time is unusable readable), samples an FBX/glTF/Collada animation
  // at this rate instead of its key rate, and gives arrays their rate.
  std::optional<double> fps;
  // FBX, glTF, Collada: the animation to read, by name or 0-based index
  // ("" = the first).
  std::string animation;
  // .npy, .npz: the skeleton of the joint positions: "humanml3d", "kit",
  // "smpl24" (skeleton_presets.h) or a skeleton JSON file.
  std::string skeleton;
  // .npz: the array to read ("" = the first of shape (frames, joints, 3)).
  std::string array;
};

struct LoadedMotion {
  Poses poses;
  // One line each, "file:line: warning: ..." (e.g. fewer frame lines than
  // declared: the complete frames are kept). The caller decides whether to show them.
  std::vector<std::string> warnings;
};

// Reads the motion at `path` ("-": standard input) and computes its poses.
// Throws InputError (file:line[:col]) for malformed input and for a file
// that holds a skeleton but no frames; RequestError for a bad option, naming
// its field: "frames" (a selection outside the motion or backwards),
// "format", "fps", "animation", "skeleton", "array".
LoadedMotion load_motion(const std::string& path, const LoadOptions& options = {});

// What a motion file holds, judged on at most kAnalysisFrames evenly spaced
// frames, so that describing a long capture costs a fraction of loading it
// (the up axis, body height and helper links agree with load_motion's).
struct MotionSummary {
  std::string file;    // as given
  std::string format;  // format_title(): "BVH", "FBX", "glTF 2.0", ...
  std::string reader;  // what read it: "dyncomic BVH reader", "Assimp 5.2.5", ...
  // FBX, glTF, Collada: every animation of the file by name, and the one
  // described (-1: the file holds none).
  std::vector<std::string> animations;
  int animation_index = -1;
  std::string skeleton;  // arrays: the skeleton they were read with
  std::string array;     // .npz: the array read
  int subjects = 0, joints = 0, end_sites = 0;
  int channels = 0;       // animated values per frame (0 where the format stores positions)
  int frame_count = 0;    // 0: a skeleton only (up axis and height judged on its rest pose)
  double frame_time = 0;  // seconds; 0 for a skeleton only
  UpAxis up = UpAxis::kPosY;
  bool up_from_option = false;  // LoadOptions::up was given, not detected
  double body_height = 0;       // file units
  LengthUnit unit_guess = LengthUnit::kUnknown;
  // Links whose length changes over the motion ("joint_Root->Hips"): helpers
  // the method leaves out of drawing and comparison.
  std::vector<std::string> helper_links;
  std::vector<std::string> warnings;

  double duration() const { return frame_count * frame_time; }
};
MotionSummary describe_motion(const std::string& path, const LoadOptions& options = {});

}  // namespace dyncomic
