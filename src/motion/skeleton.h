// The skeleton of a motion: joints in depth-first order, parents before children.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace dyncomic {

// One animated degree of freedom of a joint, as named in a BVH CHANNELS line.
enum class Channel : std::uint8_t {
  kXposition,
  kYposition,
  kZposition,
  kXrotation,
  kYrotation,
  kZrotation,
};

// A joint or an end site. End sites are joints without channels whose name is
// "End Site" (as in the file and in ../shared/data/reference/*.ref.json).
struct Joint {
  std::string name;
  int parent = -1;                                   // index into Skeleton::joints; -1 for a root
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // from the parent, file units
  std::vector<Channel> channels;                     // in file order; 0, 3 or 6 of them
  int first_channel = 0;                             // index of channels[0] in a frame's values
  bool is_end_site = false;
  int line = 0;  // 1-based line of its ROOT/JOINT/End Site keyword
};

// All joints of all subjects (several ROOTs are several subjects), flattened
// depth first so that `joints[j].parent < j` for every non-root joint.
struct Skeleton {
  std::vector<Joint> joints;
  int channel_count = 0;  // values per frame, summed over all joints

  int joint_count() const { return static_cast<int>(joints.size()); }
};

}  // namespace dyncomic
