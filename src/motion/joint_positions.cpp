#include "dyncomic/motion/joint_positions.h"

#include <cassert>

#include "dyncomic/motion/forward_kinematics.h"

namespace dyncomic {

Poses poses_from_positions(const std::string& source, const std::vector<std::string>& names,
                           const std::vector<int>& parents,
                           const std::vector<std::uint8_t>& end_sites, std::size_t frames,
                           std::span<const double> xyz, double frame_time) {
  const std::size_t joints = names.size();
  assert(parents.size() == joints && xyz.size() == frames * joints * 3);
  // Depth first from each root, children in index order, without recursion.
  std::vector<std::vector<int>> children(joints);
  std::vector<int> roots;
  for (std::size_t j = 0; j < joints; ++j)
    (parents[j] < 0 ? roots : children[static_cast<std::size_t>(parents[j])])
        .push_back(static_cast<int>(j));
  std::vector<int> order;  // new index → the given one
  std::vector<int> new_index(joints, -1);
  std::vector<int> subject_of;
  int subject = -1;
  for (int root : roots) {
    ++subject;
    std::vector<int> stack{root};
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      new_index[static_cast<std::size_t>(j)] = static_cast<int>(order.size());
      order.push_back(j);
      subject_of.push_back(subject);
      const auto& kids = children[static_cast<std::size_t>(j)];
      for (auto k = kids.rbegin(); k != kids.rend(); ++k) stack.push_back(*k);
    }
  }
  assert(order.size() == joints);  // no cycles: every joint hangs from a root

  Poses poses;
  poses.source = source;
  poses.frame_count = static_cast<int>(frames);
  poses.frame_time = frame_time;
  for (std::size_t n = 0; n < joints; ++n) {
    const auto j = static_cast<std::size_t>(order[n]);
    poses.joint_names.push_back(names[j]);
    poses.parents.push_back(parents[j] < 0 ? -1 : new_index[static_cast<std::size_t>(parents[j])]);
    poses.is_end_site.push_back(end_sites.empty() ? 0 : end_sites[j]);
    poses.subject.push_back(subject_of[n]);
  }
  poses.positions.resize(frames * joints);
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t n = 0; n < joints; ++n) {
      const double* p = xyz.data() + (f * joints + static_cast<std::size_t>(order[n])) * 3;
      poses.positions[f * joints + n] = Eigen::Vector3d(p[0], p[1], p[2]);
    }
  }
  mark_bones(poses);
  return poses;
}

}  // namespace dyncomic
