// Poses JSON (see poses_json_reader.h).
#include "dyncomic/motion/poses_json_reader.h"

#include <cmath>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/input_file.h"
#include "dyncomic/motion/joint_positions.h"
#include "dyncomic/motion/json_input.h"
#include "dyncomic/motion/normalize.h"
#include "dyncomic/motion/skeleton_presets.h"

namespace dyncomic {
namespace {

// Parsed JSON takes several times its text in memory: a 20-minute capture
// of a 31-joint skeleton at 120 fps is about 250 MB of text.
constexpr std::size_t kMaxPosesJsonBytes = std::size_t{512} << 20;
// Positions beyond this many file units are corruption (as in the BVH reader).
constexpr double kMaxAbsValue = 1e9;
// Poses beyond this many joint positions are refused (as forward_kinematics.h does).
constexpr std::size_t kMaxPositions = std::size_t{64} << 20;

[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw InputError({path, 0, 0}, message);
}

}  // namespace

PosesFile read_poses_json_file(const std::string& path, std::optional<double> fps,
                               std::vector<std::string>* /*warnings*/) {
  const InputFile file(path, kMaxPosesJsonBytes);
  const nlohmann::json json = parse_json(file.bytes(), path);
  if (!json.is_object())
    fail(path, "expected a JSON object of poses (\"joints\", \"parents\", \"positions\")");
  const auto member = [&](const char* key) { return json.find(key); };

  const auto joints = member("joints");
  if (joints == json.end() || !joints->is_array() || joints->empty())
    fail(path, "expected \"joints\": a list of joint names");
  std::vector<std::string> names;
  std::vector<std::uint8_t> end_sites;
  for (std::size_t j = 0; j < joints->size(); ++j) {
    if (!(*joints)[j].is_string()) fail(path, "joints[" + std::to_string(j) + "] is not a name");
    names.push_back((*joints)[j].get<std::string>());
    end_sites.push_back(names.back() == "End Site");
  }
  const auto parents_json = member("parents");
  if (parents_json == json.end() || !parents_json->is_array()) {
    fail(path,
         "expected \"parents\": a list of parent indices (-1 for a root), one per joint "
         "(older versions of dyncomic did not write it)");
  }
  if (parents_json->size() != names.size()) {
    fail(path, std::to_string(names.size()) + " joints but " +
                   std::to_string(parents_json->size()) + " parents");
  }
  std::vector<int> parents;
  for (std::size_t j = 0; j < names.size(); ++j) {
    const auto& parent = (*parents_json)[j];
    const long long value = parent.is_number_integer() ? parent.get<long long>() : -2;
    if (value < -1 || value >= static_cast<long long>(names.size()))
      fail(path, "parents[" + std::to_string(j) + "]: expected -1 or a joint index");
    parents.push_back(static_cast<int>(value));
  }
  if (const std::string problem = check_parents(parents, names); !problem.empty())
    fail(path, problem);

  const auto positions = member("positions");
  if (positions == json.end() || !positions->is_array() || positions->empty())
    fail(path, "expected \"positions\": per frame, one [x, y, z] per joint");
  const std::size_t frames = positions->size();
  if (frames > kMaxPositions / names.size()) fail(path, "too large: over 64 Mi joint positions");
  std::vector<double> xyz;
  xyz.reserve(frames * names.size() * 3);
  for (std::size_t f = 0; f < frames; ++f) {
    const auto& frame = (*positions)[f];
    if (!frame.is_array() || frame.size() != names.size()) {
      fail(path, "positions[" + std::to_string(f) + "]: expected " + std::to_string(names.size()) +
                     " positions, one per joint");
    }
    for (std::size_t j = 0; j < names.size(); ++j) {
      const auto& p = frame[j];
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
          !p[2].is_number()) {
        fail(path,
             "positions[" + std::to_string(f) + "][" + std::to_string(j) + "]: expected [x, y, z]");
      }
      for (int axis = 0; axis < 3; ++axis) {
        const double value = p[static_cast<std::size_t>(axis)].get<double>();
        if (!std::isfinite(value) || std::abs(value) > kMaxAbsValue) {
          fail(path, "positions[" + std::to_string(f) + "][" + std::to_string(j) +
                         "]: value out of range");
        }
        xyz.push_back(value);
      }
    }
  }

  // The frames written: evenly spaced source frames (`--every N` keeps every
  // N-th), so the frame time is N of the source's.
  int first_frame = 0, step = 1;
  if (const auto list = member("frames"); list != json.end()) {
    if (!list->is_array() || list->size() != frames)
      fail(path, "\"frames\" must list one source frame per entry of \"positions\"");
    for (std::size_t f = 0; f < frames; ++f)
      if (!(*list)[f].is_number_integer() || (*list)[f].get<long long>() < 0 ||
          (*list)[f].get<long long>() > (1LL << 30))
        fail(path, "frames[" + std::to_string(f) + "] is not a frame number");
    first_frame = (*list)[0].get<int>();
    if (frames > 1) step = (*list)[1].get<int>() - first_frame;
    for (std::size_t f = 1; f < frames; ++f)
      if ((*list)[f].get<long long>() - (*list)[f - 1].get<long long>() != step || step <= 0)
        fail(path, "\"frames\" must be evenly spaced and increasing (frame " + std::to_string(f) +
                       " breaks the spacing)");
  }
  double frame_time = 0;
  if (fps) {
    frame_time = 1.0 / *fps;
  } else {
    const auto time = member("frame_time");
    if (time == json.end())
      throw RequestError("fps", "", path + " gives no \"frame_time\": give the frame rate");
    if (!time->is_number() || !(time->get<double>() > 0) || !std::isfinite(time->get<double>()))
      fail(path, "\"frame_time\" must be a positive number of seconds");
    frame_time = time->get<double>() * step;
  }

  PosesFile result;
  result.poses = poses_from_positions(path, names, parents, end_sites, frames, xyz, frame_time);
  result.poses.first_source_frame = step == 1 ? first_frame : 0;
  if (const auto space = member("space"); space != json.end() && *space == "normalized") {
    result.up = UpAxis::kPosY;
  } else if (const auto up = member("up_axis"); up != json.end()) {
    result.up = up->is_string() ? parse_up_axis(up->get<std::string>()) : std::nullopt;
    if (!result.up) fail(path, "\"up_axis\" must be one of y, z, x, -y, -z, -x");
  }
  return result;
}

}  // namespace dyncomic
