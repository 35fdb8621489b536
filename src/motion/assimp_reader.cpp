// FBX, glTF 2.0 and Collada through Assimp (see assimp_reader.h).
//
// Assimp parses the file into an aiScene; we take the skeleton from its node
// tree and sample the chosen animation at its own key rate, composing each
// node's local transform (translation · rotation · scale) down the tree in
// double precision. Everything Assimp says goes through one error path:
// import failures (a null scene), exceptions, and the limits we set on the
// bytes opened and the time taken.
#include "dyncomic/motion/assimp_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <string_view>
#include <thread>
#include <unordered_map>

#include <Eigen/Geometry>
#include <assimp/BaseImporter.h>
#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/config.h>
#include <assimp/importerdesc.h>
#include <assimp/scene.h>
#include <assimp/version.h>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/forward_kinematics.h"
#include "dyncomic/motion/gltf_check.h"
#include "dyncomic/motion/input_file.h"

namespace dyncomic {
namespace {

// Assimp leaves mTicksPerSecond 0 where a file does not say; its own viewer
// then takes 25 ticks per second, and so do we.
constexpr double kDefaultTicksPerSecond = 25.0;
// An animation with a single key has no key rate: it is one frame, shown at
// this rate unless one is given.
constexpr double kSingleKeyFps = 30.0;
// Joint positions beyond this many file units are corruption (as in the BVH
// reader: no capture comes near it).
constexpr double kMaxAbsPosition = 1e9;
// Poses beyond this many joint positions are refused rather than allocated
// (as forward_kinematics.h refuses them for BVH).
constexpr std::size_t kMaxPositions = std::size_t{64} << 20;
// At the keys' own rate, at most this many frames per key of the longest
// key array (keys of a still joint or an eased curve may be sparse, but an
// animation keyed a thousand times more sparsely than its own rate is none).
constexpr double kMaxFramesPerKey = 1000;
// Assimp's messages are cut to this many characters in ours.
constexpr std::size_t kMaxMessage = 200;
// Frames per thread below which threads cost more than they save.
constexpr std::size_t kFramesPerThread = 512;

[[noreturn]] void fail(const std::string& path, const std::string& message,
                       std::string remedy_field = {}) {
  throw InputError({path, 0, 0}, message, std::move(remedy_field));
}

// Assimp's message as one line of ours.
std::string one_line(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  const auto first = text.find_first_not_of(' ');
  const auto last = text.find_last_not_of(' ');
  text = first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
  if (text.size() > kMaxMessage) text = text.substr(0, kMaxMessage) + "...";
  return text.empty() ? std::string("no reason given") : text;
}

// Every file an import opens is counted once against a budget: a .gltf
// with its buffers, or one file opened again to sniff its header.
class LimitedIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit LimitedIOSystem(std::size_t budget) : remaining_(budget) {}

  Assimp::IOStream* Open(const char* file, const char* mode) override {
    std::error_code error;
    const std::string name(file);
    if (!opened_.contains(name)) {
      const auto size = std::filesystem::file_size(name, error);
      if (!error) {
        if (size > remaining_) {
          refused_ = name;
          return nullptr;
        }
        remaining_ -= static_cast<std::size_t>(size);
      }
      opened_.insert(name);
    }
    return DefaultIOSystem::Open(file, mode);
  }

  const std::optional<std::string>& refused() const { return refused_; }

 private:
  std::size_t remaining_;
  std::set<std::string> opened_;
  std::optional<std::string> refused_;
};

// Stops the import at the first progress report past the deadline.
class DeadlineHandler : public Assimp::ProgressHandler {
 public:
  explicit DeadlineHandler(std::chrono::steady_clock::time_point deadline) : deadline_(deadline) {}
  bool Update(float /*percentage*/) override {
    if (std::chrono::steady_clock::now() > deadline_) expired_ = true;
    return !expired_;
  }
  // Expired at a progress report or since: an import that ends late is
  // refused as one stopped on time would be.
  bool expired() const { return expired_ || std::chrono::steady_clock::now() > deadline_; }

 private:
  std::chrono::steady_clock::time_point deadline_;
  bool expired_ = false;
};

std::string assimp_version() {
  return "Assimp " + std::to_string(aiGetVersionMajor()) + "." +
         std::to_string(aiGetVersionMinor()) + "." + std::to_string(aiGetVersionPatch());
}

const char* format_hint(MotionFormat format) {
  switch (format) {
    case MotionFormat::kFbx:
      return "fbx";
    case MotionFormat::kCollada:
      return "dae";
    default:
      return "glb";
  }
}

// Leaves `importer` only the readers of `format` (by the extensions Assimp
// lists for them) and hands back the others, which the caller deletes once
// the import is done (Assimp's UnregisterLoader lets go of a reader without
// deleting it). Otherwise Assimp passes a file that its own format's reader
// refuses to any other reader whose signature test it passes: found by
// fuzzing, a damaged .gltf went to the OpenGEX reader, which read past the
// end of the file's buffer.
std::vector<std::unique_ptr<Assimp::BaseImporter>> keep_only_readers_of(Assimp::Importer& importer,
                                                                        MotionFormat format) {
  const std::vector<std::string_view> extensions =
      format == MotionFormat::kFbx       ? std::vector<std::string_view>{"fbx"}
      : format == MotionFormat::kCollada ? std::vector<std::string_view>{"dae"}
                                         : std::vector<std::string_view>{"gltf", "glb"};
  std::vector<Assimp::BaseImporter*> others;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    const aiImporterDesc* description = importer.GetImporterInfo(i);
    bool takes = false;
    if (description && description->mFileExtensions) {
      std::string_view listed = description->mFileExtensions;
      while (!listed.empty() && !takes) {
        const std::size_t space = listed.find(' ');
        const std::string_view extension = listed.substr(0, space);
        takes = std::find(extensions.begin(), extensions.end(), extension) != extensions.end();
        listed.remove_prefix(space == std::string_view::npos ? listed.size() : space + 1);
      }
    }
    if (!takes) others.push_back(importer.GetImporter(i));
  }
  std::vector<std::unique_ptr<Assimp::BaseImporter>> removed;
  for (Assimp::BaseImporter* reader : others)
    if (importer.UnregisterLoader(reader) == aiReturn_SUCCESS) removed.emplace_back(reader);
  return removed;
}

struct SceneNode {
  const aiNode* node = nullptr;
  int parent = -1;  // index into the preorder list
  int depth = 0;
};

// The node tree in preorder (parents before children, children in file
// order), without recursion.
std::vector<SceneNode> preorder(const aiNode* root) {
  std::vector<SceneNode> nodes;
  std::vector<SceneNode> stack{{root, -1, 0}};
  while (!stack.empty()) {
    const SceneNode top = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(nodes.size());
    nodes.push_back(top);
    const aiNode* node = top.node;
    if (!node->mChildren) continue;
    for (unsigned c = node->mNumChildren; c-- > 0;)
      if (node->mChildren[c]) stack.push_back({node->mChildren[c], index, top.depth + 1});
  }
  return nodes;
}

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

// The chosen animation: by name first, then by index; nullopt for "".
int choose_animation(const aiScene& scene, const std::string& request) {
  if (request.empty()) return 0;
  for (unsigned a = 0; a < scene.mNumAnimations; ++a)
    if (scene.mAnimations[a] && request == scene.mAnimations[a]->mName.C_Str())
      return static_cast<int>(a);
  unsigned index = 0;
  const auto parsed = std::from_chars(request.data(), request.data() + request.size(), index);
  if (parsed.ec == std::errc() && parsed.ptr == request.data() + request.size() &&
      index < scene.mNumAnimations)
    return static_cast<int>(index);
  std::string names;
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    names += (a ? ", " : "") + std::to_string(a) + " '" +
             (scene.mAnimations[a] ? scene.mAnimations[a]->mName.C_Str() : "") + "'";
  }
  throw RequestError("animation", request,
                     scene.mNumAnimations == 0
                         ? std::string("the file holds no animation")
                         : "the file holds " + std::to_string(scene.mNumAnimations) + " animation" +
                               (scene.mNumAnimations == 1 ? "" : "s") + ": " + names);
}

// The median of the positive intervals between consecutive key times,
// ignoring noise; 0 when there are fewer than two keys.
template <typename Key>
double median_interval(const Key* keys, unsigned count, std::vector<double>& buffer) {
  buffer.clear();
  for (unsigned k = 1; k < count; ++k) {
    const double step = keys[k].mTime - keys[k - 1].mTime;
    if (step > 0 && std::isfinite(step)) buffer.push_back(step);
  }
  if (buffer.empty()) return 0;
  const auto middle = buffer.begin() + static_cast<std::ptrdiff_t>(buffer.size() / 2);
  std::nth_element(buffer.begin(), middle, buffer.end());
  return *middle;
}

// Where the key times of an animation lie and how far apart they are.
struct KeyTiming {
  double first = std::numeric_limits<double>::infinity();
  double last = -std::numeric_limits<double>::infinity();
  double interval = 0;        // the key rate's period, in ticks; 0: a single key time
  std::size_t most_keys = 0;  // the longest key array's length
};

KeyTiming key_timing(const aiAnimation& animation) {
  KeyTiming timing;
  std::vector<double> buffer;
  // Per key array: its median interval (which a key dropped here and there
  // or rounding noise leaves alone) and how many intervals it has.
  std::vector<std::pair<double, std::size_t>> medians;
  auto take = [&](const auto* keys, unsigned count) {
    if (!keys || count == 0) return;
    timing.most_keys = std::max<std::size_t>(timing.most_keys, count);
    for (unsigned k = 0; k < count; ++k) {
      if (!std::isfinite(keys[k].mTime)) continue;
      timing.first = std::min(timing.first, keys[k].mTime);
      timing.last = std::max(timing.last, keys[k].mTime);
    }
    const double median = median_interval(keys, count, buffer);
    if (median > 0) medians.emplace_back(median, buffer.size());
  };
  for (unsigned c = 0; c < animation.mNumChannels; ++c) {
    const aiNodeAnim* channel = animation.mChannels ? animation.mChannels[c] : nullptr;
    if (!channel) continue;
    take(channel->mPositionKeys, channel->mNumPositionKeys);
    take(channel->mRotationKeys, channel->mNumRotationKeys);
    take(channel->mScalingKeys, channel->mNumScalingKeys);
  }
  // The rate is the arrays' median interval weighted by their intervals: the
  // dense, evenly keyed arrays outweigh a sparse one (two keys of a still
  // joint) and one that Assimp subdivided (its FBX reader inserts keys where
  // an Euler curve turns more than 180 degrees between two keys).
  double interval = std::numeric_limits<double>::infinity();
  if (!medians.empty()) {
    std::sort(medians.begin(), medians.end());
    std::size_t total = 0;
    for (const auto& [median, weight] : medians) total += weight;
    std::size_t seen = 0;
    for (const auto& [median, weight] : medians) {
      seen += weight;
      if (2 * seen >= total) {
        interval = median;
        break;
      }
    }
  }
  timing.interval = std::isfinite(interval) ? interval : 0;
  return timing;
}

// The index of the last key at or before `time` (0 before the first),
// starting the search from `hint` when it is not past it.
template <typename Key>
unsigned key_before(const Key* keys, unsigned count, double time, unsigned& hint) {
  if (hint >= count || keys[hint].mTime > time) hint = 0;
  if (count > 8 && hint + 8 < count && keys[hint + 8].mTime <= time) {
    const Key* found = std::upper_bound(keys + hint, keys + count, time,
                                        [](double t, const Key& key) { return t < key.mTime; });
    hint = static_cast<unsigned>(std::max<std::ptrdiff_t>(found - keys - 1, 0));
  }
  while (hint + 1 < count && keys[hint + 1].mTime <= time) ++hint;
  return hint;
}

Eigen::Vector3d lerp_keys(const aiVectorKey* keys, unsigned count, double time, unsigned& hint) {
  const unsigned k = key_before(keys, count, time, hint);
  const Eigen::Vector3d a(keys[k].mValue.x, keys[k].mValue.y, keys[k].mValue.z);
  if (k + 1 >= count || time <= keys[k].mTime) return a;
  const Eigen::Vector3d b(keys[k + 1].mValue.x, keys[k + 1].mValue.y, keys[k + 1].mValue.z);
  const double span = keys[k + 1].mTime - keys[k].mTime;
  return span > 0 ? a + (b - a) * ((time - keys[k].mTime) / span) : a;
}

Eigen::Quaterniond slerp_keys(const aiQuatKey* keys, unsigned count, double time, unsigned& hint) {
  const unsigned k = key_before(keys, count, time, hint);
  const aiQuaternion& qa = keys[k].mValue;
  const Eigen::Quaterniond a(qa.w, qa.x, qa.y, qa.z);
  if (k + 1 >= count || time <= keys[k].mTime) return a.normalized();
  const aiQuaternion& qb = keys[k + 1].mValue;
  const Eigen::Quaterniond b(qb.w, qb.x, qb.y, qb.z);
  const double span = keys[k + 1].mTime - keys[k].mTime;
  return span > 0 ? a.normalized().slerp((time - keys[k].mTime) / span, b.normalized())
                  : a.normalized();
}

// One joint of the skeleton as sampling needs it.
struct JointSampler {
  int parent = -1;
  const aiNodeAnim* channel = nullptr;
  Eigen::Matrix4d rest = Eigen::Matrix4d::Identity();  // the node's own transform
  // The rest transform decomposed, for the parts the channel does not key.
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scaling = Eigen::Vector3d::Ones();
};

Eigen::Matrix4d local_transform(const JointSampler& joint, double time,
                                std::array<unsigned, 3>& hint) {
  const aiNodeAnim* channel = joint.channel;
  if (!channel) return joint.rest;
  const Eigen::Vector3d t =
      channel->mNumPositionKeys && channel->mPositionKeys
          ? lerp_keys(channel->mPositionKeys, channel->mNumPositionKeys, time, hint[0])
          : joint.translation;
  const Eigen::Quaterniond r =
      channel->mNumRotationKeys && channel->mRotationKeys
          ? slerp_keys(channel->mRotationKeys, channel->mNumRotationKeys, time, hint[1])
          : joint.rotation;
  const Eigen::Vector3d s =
      channel->mNumScalingKeys && channel->mScalingKeys
          ? lerp_keys(channel->mScalingKeys, channel->mNumScalingKeys, time, hint[2])
          : joint.scaling;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r.toRotationMatrix() * s.asDiagonal();
  m.topRightCorner<3, 1>() = t;
  return m;
}

}  // namespace

SceneMotion read_scene_file(const std::string& path, const SceneReadOptions& options,
                            std::vector<std::string>* warnings) {
  if (options.fps && !(*options.fps > 0 && std::isfinite(*options.fps)))
    throw RequestError("fps", std::to_string(*options.fps), "a frame rate must be positive");

  Assimp::Importer importer;
  const std::vector<std::unique_ptr<Assimp::BaseImporter>> other_readers =
      keep_only_readers_of(importer, options.format);
  auto* io = new LimitedIOSystem(options.max_file_bytes);
  importer.SetIOHandler(io);  // the importer owns it
  DeadlineHandler* deadline = nullptr;
  if (options.time_limit) {
    deadline = new DeadlineHandler(std::chrono::steady_clock::now() + *options.time_limit);
    importer.SetProgressHandler(deadline);  // the importer owns it
  }
  // Fold FBX's pivot helper nodes ("Hips_$AssimpFbx$_Translation") into the
  // joints they belong to, so that the skeleton is the file's own joints.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);

  const aiScene* scene = nullptr;
  std::unique_ptr<InputFile> input;  // standard input, read whole
  try {
    if (path == "-") {
      input = std::make_unique<InputFile>(path, options.max_file_bytes);
      if (options.format == MotionFormat::kGltf) check_gltf_document(input->bytes(), path);
      scene = importer.ReadFileFromMemory(input->bytes().data(), input->bytes().size(), 0,
                                          format_hint(options.format));
    } else {
      std::error_code error;
      if (std::filesystem::is_directory(path, error)) fail(path, "is a folder, not a motion file");
      if (!std::filesystem::exists(path, error)) fail(path, "cannot open the motion file");
      // (A file over the byte budget is left to the import, which refuses
      // it as it refuses buffers over the budget.)
      if (options.format == MotionFormat::kGltf &&
          std::filesystem::file_size(path, error) <= options.max_file_bytes && !error)
        check_gltf_document(InputFile(path, options.max_file_bytes).bytes(), path);
      scene = importer.ReadFile(path, 0);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    fail(path, "Assimp cannot read it: " + one_line(e.what()));
  }
  if (io->refused()) {
    fail(path, "the import would open more than the " + byte_size_text(options.max_file_bytes) +
                   " this reader accepts (" + *io->refused() + ")");
  }
  if (deadline && deadline->expired()) {
    fail(path, "the import took longer than the " + std::to_string(options.time_limit->count()) +
                   " ms allowed");
  }
  if (!scene) {
    const std::string error = one_line(importer.GetErrorString());
    // Assimp picks its reader by extension and content; none taking the
    // file means it is not of the format its name says.
    if (error.starts_with("No suitable reader found"))
      fail(path, "not a " + std::string(format_title(options.format)) +
                     " file Assimp can read (none of its readers accepts it)");
    fail(path, "Assimp cannot read it: " + error);
  }
  if (!scene->mRootNode) fail(path, "the file holds no nodes");

  SceneMotion result;
  result.reader = assimp_version();
  for (unsigned a = 0; a < scene->mNumAnimations; ++a)
    result.animations.emplace_back(
        scene->mAnimations && scene->mAnimations[a] ? scene->mAnimations[a]->mName.C_Str() : "");
  const aiAnimation* animation = nullptr;
  if (scene->mNumAnimations > 0 && scene->mAnimations) {
    result.animation_index = choose_animation(*scene, options.animation);
    animation = scene->mAnimations[result.animation_index];
  } else if (!options.animation.empty()) {
    choose_animation(*scene, options.animation);  // throws: the file holds none
  }
  result.has_animation = animation && animation->mNumChannels > 0;

  // The skeleton: animated nodes and skin joints, their ancestors up to
  // their common root, and the mesh-free subtrees below them.
  const std::vector<SceneNode> nodes = preorder(scene->mRootNode);
  std::unordered_map<std::string, int> by_name;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
    by_name.emplace(nodes[i].node->mName.C_Str(), i);
  std::vector<const aiNodeAnim*> channel_of(nodes.size(), nullptr);
  std::vector<std::uint8_t> chosen(nodes.size(), 0);
  if (result.has_animation) {
    for (unsigned c = 0; c < animation->mNumChannels; ++c) {
      const aiNodeAnim* channel = animation->mChannels ? animation->mChannels[c] : nullptr;
      if (!channel) continue;
      const auto found = by_name.find(channel->mNodeName.C_Str());
      if (found == by_name.end()) continue;
      if (!channel_of[found->second]) channel_of[found->second] = channel;
      chosen[found->second] = 1;
    }
  }
  for (unsigned m = 0; m < scene->mNumMeshes && scene->mMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!mesh || !mesh->mBones) continue;
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      if (!mesh->mBones[b]) continue;
      const auto found = by_name.find(mesh->mBones[b]->mName.C_Str());
      if (found != by_name.end()) chosen[found->second] = 1;
    }
  }
  int root = -1;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    if (!chosen[i]) continue;
    if (root < 0) {
      root = i;
      continue;
    }
    int a = root, b = i;
    while (nodes[a].depth > nodes[b].depth) a = nodes[a].parent;
    while (nodes[b].depth > nodes[a].depth) b = nodes[b].parent;
    while (a != b) a = nodes[a].parent, b = nodes[b].parent;
    root = a;
  }
  if (root < 0) {
    fail(path, animation ? "the animation moves no node of the file"
                         : "the file holds no animation and no skin: no skeleton to read");
  }
  std::vector<std::uint8_t> in_skeleton(nodes.size(), 0);
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
    for (int n = i; chosen[i] && n >= 0 && !in_skeleton[n]; n = n == root ? -1 : nodes[n].parent)
      in_skeleton[n] = 1;
  // Subtrees holding a mesh, camera or light are not part of the body.
  std::set<std::string> scenery;
  for (unsigned c = 0; c < scene->mNumCameras && scene->mCameras; ++c)
    if (scene->mCameras[c]) scenery.insert(scene->mCameras[c]->mName.C_Str());
  for (unsigned l = 0; l < scene->mNumLights && scene->mLights; ++l)
    if (scene->mLights[l]) scenery.insert(scene->mLights[l]->mName.C_Str());
  std::vector<std::uint8_t> holds_scenery(nodes.size(), 0);
  for (int i = static_cast<int>(nodes.size()); i-- > 0;) {
    const aiNode* node = nodes[i].node;
    if (node->mNumMeshes > 0 || scenery.contains(node->mName.C_Str())) holds_scenery[i] = 1;
    if (holds_scenery[i] && nodes[i].parent >= 0) holds_scenery[nodes[i].parent] = 1;
  }
  for (int i = root + 1; i < static_cast<int>(nodes.size()); ++i) {
    const int parent = nodes[i].parent;
    if (!in_skeleton[i] && parent >= 0 && in_skeleton[parent] && !holds_scenery[i])
      in_skeleton[i] = 1;
  }

  // The joints in preorder; the world transform above the skeleton's root.
  std::vector<JointSampler> joints;
  std::vector<int> joint_of(nodes.size(), -1);
  Poses& poses = result.poses;
  poses.source = path;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    if (!in_skeleton[i]) continue;
    const aiNode* node = nodes[i].node;
    JointSampler joint;
    joint.parent = i == root ? -1 : joint_of[nodes[i].parent];
    joint.channel = result.has_animation ? channel_of[i] : nullptr;
    joint.rest = to_eigen(node->mTransformation);
    aiVector3D scaling, position;
    aiQuaternion rotation;
    node->mTransformation.Decompose(scaling, rotation, position);
    joint.translation = {position.x, position.y, position.z};
    joint.rotation = Eigen::Quaterniond(rotation.w, rotation.x, rotation.y, rotation.z);
    joint.scaling = {scaling.x, scaling.y, scaling.z};
    joint_of[i] = static_cast<int>(joints.size());
    joints.push_back(joint);
    std::string name = node->mName.C_Str();
    if (name.empty()) name = "(unnamed node " + std::to_string(joints.size() - 1) + ")";
    poses.joint_names.push_back(std::move(name));
    poses.parents.push_back(joint.parent);
    poses.subject.push_back(0);
    poses.is_end_site.push_back(joint.channel == nullptr);  // until a child shows it is no leaf
  }
  // A leaf of the skeleton that the animation does not move marks where a
  // bone ends, as a BVH End Site does (exporters make them skin joints too).
  for (const JointSampler& joint : joints)
    if (joint.parent >= 0) poses.is_end_site[static_cast<std::size_t>(joint.parent)] = 0;
  Eigen::Matrix4d above_root = Eigen::Matrix4d::Identity();
  for (int n = nodes[root].parent; n >= 0; n = nodes[n].parent)
    above_root = to_eigen(nodes[n].node->mTransformation) * above_root;

  // Sample times: the key rate, or the rate asked for.
  const double ticks_per_second = animation && animation->mTicksPerSecond > 0
                                      ? animation->mTicksPerSecond
                                      : kDefaultTicksPerSecond;
  KeyTiming timing;
  if (result.has_animation) timing = key_timing(*animation);
  if (!(timing.first <= timing.last)) timing.first = timing.last = 0;
  double interval = timing.interval;  // ticks
  if (options.fps) {
    interval = ticks_per_second / *options.fps;
  } else if (interval <= 0) {
    interval = ticks_per_second / kSingleKeyFps;
    if (result.has_animation && warnings) {
      warnings->push_back(path + ": warning: the animation has a single key time; taking it " +
                          "as one frame at " + std::to_string(static_cast<int>(kSingleKeyFps)) +
                          " fps");
    }
  }
  const double span_frames = (timing.last - timing.first) / interval;
  // Keys evenly spaced give a frame per key; a few keys spread over a long
  // span with a short interval somewhere give frames by the million out of
  // nothing (found by fuzzing: the garbage key times Assimp reads from a
  // glTF accessor without its componentType). Sampled at the keys' own
  // rate, no animation has more than kMaxFramesPerKey frames per key of
  // its longest key array.
  if (!options.fps && result.has_animation &&
      !(span_frames + 1 <=
        kMaxFramesPerKey * static_cast<double>(std::max<std::size_t>(1, timing.most_keys)))) {
    fail(path,
         "the key times are no rate: sampling at the keys' interval gives " +
             std::to_string(static_cast<long long>(std::min(span_frames, 1e18))) +
             " frames, but the longest key array holds " + std::to_string(timing.most_keys) +
             " keys; give the frame rate to sample it at",
         "fps");
  }
  const std::size_t joint_count = joints.size();
  const double max_frames =
      static_cast<double>(kMaxPositions / std::max<std::size_t>(1, joint_count));
  if (!(span_frames + 1 <= max_frames)) {
    fail(path,
         "too large: sampling the animation at its key rate gives " +
             std::to_string(static_cast<long long>(std::min(span_frames, 1e18))) + " frames of " +
             std::to_string(joint_count) + " joints, over the limit of " +
             std::to_string(kMaxPositions) + " joint positions; a lower frame rate helps",
         "fps");
  }
  const auto frames = static_cast<std::size_t>(std::floor(span_frames + 0.5)) + 1;
  // Spread the frames evenly over the keys' span, so that every sample lands
  // on a key where the keys are evenly spaced: key times stored as float
  // seconds (glTF) drift from a period measured between two of them by a
  // fraction of a frame over a long take.
  if (!options.fps && frames > 1)
    interval = (timing.last - timing.first) / static_cast<double>(frames - 1);
  poses.frame_count = static_cast<int>(frames);
  poses.frame_time = interval / ticks_per_second;
  poses.positions.resize(frames * joint_count);

  // Frames are independent: split them over the cores.
  auto sample_range = [&](std::size_t begin, std::size_t end) {
    std::vector<Eigen::Matrix4d> world(joint_count);
    std::vector<std::array<unsigned, 3>> hints(joint_count, {0, 0, 0});
    for (std::size_t f = begin; f < end; ++f) {
      const double time = std::min(timing.first + static_cast<double>(f) * interval, timing.last);
      for (std::size_t j = 0; j < joint_count; ++j) {
        const JointSampler& joint = joints[j];
        const Eigen::Matrix4d local = local_transform(joint, time, hints[j]);
        world[j] =
            (joint.parent < 0 ? above_root : world[static_cast<std::size_t>(joint.parent)]) * local;
        poses.positions[f * joint_count + j] = world[j].topRightCorner<3, 1>();
      }
    }
  };
  const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads =
      std::clamp<std::size_t>(frames / kFramesPerThread, 1, std::min<std::size_t>(hardware, 8));
  if (threads == 1) {
    sample_range(0, frames);
  } else {
    std::vector<std::jthread> workers;
    const std::size_t chunk = (frames + threads - 1) / threads;
    for (std::size_t t = 0; t < threads; ++t) {
      const std::size_t begin = t * chunk, end = std::min(frames, begin + chunk);
      if (begin < end) workers.emplace_back(sample_range, begin, end);
    }
  }
  for (std::size_t i = 0; i < poses.positions.size(); ++i) {
    const Eigen::Vector3d& p = poses.positions[i];
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxAbsPosition) {
      fail(path, "the animation puts joint '" + poses.joint_names[i % joint_count] +
                     "' out of range at frame " + std::to_string(i / joint_count));
    }
  }
  mark_bones(poses);
  return result;
}

}  // namespace dyncomic
