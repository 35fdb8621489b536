// World positions of every joint and end site for every frame: the only input
// the later stages (snapshot/, tree/, compose/, render/) need.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace dyncomic {

// The axis a file treats as "up", as found in it: "y", "z", "-y", ...
enum class UpAxis : std::uint8_t { kPosX, kNegX, kPosY, kNegY, kPosZ, kNegZ };

// Coarse guess of the file's length unit from the body height; shown to the
// user, never used by the method (every threshold is relative to body height).
enum class LengthUnit : std::uint8_t {
  kUnknown,
  kMetre,
  kCentimetre,
  kMillimetre,
  kInch,
  kCmuUnit
};

struct Poses {
  std::string source;                    // file name, for captions and messages
  std::vector<std::string> joint_names;  // file order (depth first); end sites "End Site"
  std::vector<int> parents;              // -1 for roots; parents[j] < j
  std::vector<std::uint8_t> is_end_site;
  // 1 where the link from the joint to its parent keeps its length over the
  // motion and is not degenerate: a bone. 0 for roots and for helper links
  // such as Bandai's joint_Root→Hips, which drawing, trajectory choice and
  // pose distance leave out (docs/motion.md, "Bones, helper links, points").
  std::vector<std::uint8_t> is_bone;
  // 1 where that link's length changes over the motion (a helper link); the
  // other non-bones are roots and zero-length links (coincident joints).
  std::vector<std::uint8_t> is_helper_link;
  std::vector<int> subject;  // index of the subject (ROOT) each joint belongs to

  int frame_count = 0;
  double frame_time = 0;       // seconds per frame
  int first_source_frame = 0;  // file frame of frame 0 (after a --frames selection)
  // frame_count × joint_count positions, frame after frame:
  // positions[f * joint_count + j], in `units` of the file's length.
  std::vector<Eigen::Vector3d> positions;

  // What these positions are: the file's own axes ("file" space) or y-up
  // ("normalized" space, what the method uses). Lengths stay in file units.
  bool y_up = false;
  UpAxis file_up = UpAxis::kPosY;  // the up axis the file uses (detected or --up)
  double body_height = 0;          // standing height, file units (> 0 once normalized)
  LengthUnit unit_guess = LengthUnit::kUnknown;

  int joint_count() const { return static_cast<int>(joint_names.size()); }
  // Seconds the motion lasts: frame_count frames of frame_time each.
  double duration() const { return frame_count * frame_time; }

  std::span<const Eigen::Vector3d> frame(int f) const {
    const auto width = static_cast<std::size_t>(joint_count());
    return {positions.data() + static_cast<std::size_t>(f) * width, width};
  }
  const Eigen::Vector3d& at(int f, int j) const {
    return positions[static_cast<std::size_t>(f) * joint_names.size() +
                     static_cast<std::size_t>(j)];
  }
};

}  // namespace dyncomic
