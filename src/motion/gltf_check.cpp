#include "dyncomic/motion/gltf_check.h"

#include <algorithm>
#include <cstdint>
#include <initializer_list>

#include <nlohmann/json.hpp>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/json_input.h"

namespace dyncomic {
namespace {

using nlohmann::json;

[[noreturn]] void refuse(const std::string& path, const std::string& message) {
  throw InputError({path, 0, 0}, message);
}

// A glTF document's checker: the arrays of the root, and the place being
// checked for messages ("animations[0].channels[1]").
class Checker {
 public:
  Checker(const json& root, const std::string& path) : root_(root), path_(path) {}

  void check() {
    if (!root_.is_object()) fail("", "the document is not a JSON object");
    const json* asset = member("asset", root_);
    if (!asset || !asset->is_object() || !asset->contains("version") ||
        !(*asset)["version"].is_string())
      fail("asset", "'version' is missing (a glTF 2.0 document says \"2.0\")");
    for (const char* name :
         {"accessors", "animations", "bufferViews", "buffers", "cameras", "images", "materials",
          "meshes", "nodes", "samplers", "scenes", "skins", "textures"})
      objects(name);

    each("buffers", [&](const json& buffer, const std::string& at) {
      count(buffer, "byteLength", at, 1, true);
    });
    each("bufferViews", [&](const json& view, const std::string& at) {
      index(view, "buffer", "buffers", at, true);
      count(view, "byteLength", at, 1, true);
      count(view, "byteOffset", at, 0, false);
    });
    each("accessors", [&](const json& accessor, const std::string& at) {
      index(accessor, "bufferView", "bufferViews", at, false);
      count(accessor, "byteOffset", at, 0, false);
      count(accessor, "count", at, 1, true);
      const json* type = member("componentType", accessor);
      if (!type) fail(at, "'componentType' is missing");
      if (!type->is_number_integer() ||
          !is_one_of(type->get<std::int64_t>(), {5120, 5121, 5122, 5123, 5125, 5126}))
        fail(at, "'componentType' is not one of 5120, 5121, 5122, 5123, 5125, 5126");
      word(accessor, "type", at, {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"}, true);
    });
    each("scenes", [&](const json& scene, const std::string& at) {
      indices(scene, "nodes", "nodes", at, false);
    });
    each("nodes", [&](const json& node, const std::string& at) {
      indices(node, "children", "nodes", at, false);
      index(node, "mesh", "meshes", at, false);
      index(node, "skin", "skins", at, false);
      index(node, "camera", "cameras", at, false);
    });
    each("skins", [&](const json& skin, const std::string& at) {
      indices(skin, "joints", "nodes", at, true);
      index(skin, "skeleton", "nodes", at, false);
      index(skin, "inverseBindMatrices", "accessors", at, false);
    });
    each("meshes", [&](const json& mesh, const std::string& at) {
      const json* primitives = member("primitives", mesh);
      if (!primitives || !primitives->is_array() || primitives->empty())
        fail(at, "'primitives' is missing or empty");
      for (std::size_t p = 0; p < primitives->size(); ++p) {
        const std::string here = at + ".primitives[" + std::to_string(p) + "]";
        const json& primitive = (*primitives)[p];
        if (!primitive.is_object()) fail(here, "is not an object");
        const json* attributes = member("attributes", primitive);
        if (!attributes || !attributes->is_object()) fail(here, "'attributes' is missing");
        for (const auto& [name, accessor] : attributes->items())
          in_range(accessor, "accessors", here + ".attributes." + name);
        index(primitive, "indices", "accessors", here, false);
        index(primitive, "material", "materials", here, false);
      }
    });
    each("animations", [&](const json& animation, const std::string& at) {
      const json* samplers = member("samplers", animation);
      if (!samplers || !samplers->is_array() || samplers->empty())
        fail(at, "'samplers' is missing or empty");
      for (std::size_t s = 0; s < samplers->size(); ++s) {
        const std::string here = at + ".samplers[" + std::to_string(s) + "]";
        const json& sampler = (*samplers)[s];
        if (!sampler.is_object()) fail(here, "is not an object");
        index(sampler, "input", "accessors", here, true);
        // Key times: a scalar accessor of floats (§5.6 animation.sampler).
        const json& input = root_.at("accessors").at(sampler.at("input").get<std::size_t>());
        if (input.at("componentType") != 5126 || input.at("type") != "SCALAR")
          fail(here + ".input", "is not an accessor of float scalars (the key times)");
        index(sampler, "output", "accessors", here, true);
        word(sampler, "interpolation", here, {"LINEAR", "STEP", "CUBICSPLINE"}, false);
      }
      const json* channels = member("channels", animation);
      if (!channels || !channels->is_array() || channels->empty())
        fail(at, "'channels' is missing or empty");
      for (std::size_t c = 0; c < channels->size(); ++c) {
        const std::string here = at + ".channels[" + std::to_string(c) + "]";
        const json& channel = (*channels)[c];
        if (!channel.is_object()) fail(here, "is not an object");
        const json* sampler = member("sampler", channel);
        if (!sampler) fail(here, "'sampler' is missing");
        if (!sampler->is_number_integer() || sampler->get<std::int64_t>() < 0 ||
            sampler->get<std::int64_t>() >= static_cast<std::int64_t>(samplers->size()))
          fail(here, "'sampler' is not the index of one of the animation's samplers");
        const json* target = member("target", channel);
        if (!target || !target->is_object()) fail(here, "'target' is missing");
        // Optional in the specification (an extension may aim elsewhere),
        // but Assimp 5.2 reads it unconditionally.
        index(*target, "node", "nodes", here + ".target", true);
        word(*target, "path", here + ".target", {"translation", "rotation", "scale", "weights"},
             true);
      }
    });
  }

 private:
  [[noreturn]] void fail(const std::string& at, const std::string& message) const {
    refuse(path_, "not a valid glTF 2.0 document: " + (at.empty() ? "" : at + ": ") + message);
  }

  static const json* member(const char* name, const json& object) {
    const auto it = object.find(name);
    return it == object.end() ? nullptr : &*it;
  }

  static bool is_one_of(std::int64_t value, std::initializer_list<std::int64_t> allowed) {
    return std::find(allowed.begin(), allowed.end(), value) != allowed.end();
  }

  // An array of the root that, where present, holds objects.
  void objects(const char* name) {
    const json* array = member(name, root_);
    if (!array) return;
    if (!array->is_array()) fail(name, "is not an array");
    for (std::size_t i = 0; i < array->size(); ++i)
      if (!(*array)[i].is_object())
        fail(std::string(name) + "[" + std::to_string(i) + "]", "is not an object");
  }

  std::size_t size_of(const char* name) const {
    const json* array = member(name, root_);
    return array ? array->size() : 0;
  }

  template <typename Check>
  void each(const char* name, const Check& check_one) {
    const json* array = member(name, root_);
    if (!array) return;
    for (std::size_t i = 0; i < array->size(); ++i)
      check_one((*array)[i], std::string(name) + "[" + std::to_string(i) + "]");
  }

  void in_range(const json& value, const char* array, const std::string& at) const {
    if (!value.is_number_integer() || value.get<std::int64_t>() < 0 ||
        static_cast<std::uint64_t>(value.get<std::int64_t>()) >= size_of(array))
      fail(at, std::string("is not the index of one of the ") + array);
  }

  void index(const json& object, const char* name, const char* array, const std::string& at,
             bool required) const {
    const json* value = member(name, object);
    if (!value) {
      if (required) fail(at, std::string("'") + name + "' is missing");
      return;
    }
    in_range(*value, array, at + "." + name);
  }

  void indices(const json& object, const char* name, const char* array, const std::string& at,
               bool required) const {
    const json* value = member(name, object);
    if (!value) {
      if (required) fail(at, std::string("'") + name + "' is missing");
      return;
    }
    if (!value->is_array()) fail(at + "." + name, "is not an array");
    for (std::size_t i = 0; i < value->size(); ++i)
      in_range((*value)[i], array, at + "." + name + "[" + std::to_string(i) + "]");
  }

  void count(const json& object, const char* name, const std::string& at, std::int64_t least,
             bool required) const {
    const json* value = member(name, object);
    if (!value) {
      if (required) fail(at, std::string("'") + name + "' is missing");
      return;
    }
    if (!value->is_number_integer() || value->get<std::int64_t>() < least)
      fail(at + "." + name, "is not a whole number of at least " + std::to_string(least));
  }

  void word(const json& object, const char* name, const std::string& at,
            std::initializer_list<std::string_view> allowed, bool required) const {
    const json* value = member(name, object);
    if (!value) {
      if (required) fail(at, std::string("'") + name + "' is missing");
      return;
    }
    if (!value->is_string() || std::find(allowed.begin(), allowed.end(),
                                         value->get_ref<const std::string&>()) == allowed.end())
      fail(at + "." + name, "is not one the specification allows");
  }

  const json& root_;
  const std::string& path_;
};

// The JSON of a binary glTF container after checking its header and first
// chunk (glTF 2.0 §4.4): magic, version 2, the total length, then the first
// chunk's length and type, JSON. Assimp 5.2 takes other versions for glTF
// 1.0's container and reads past the end of a short or lying one.
std::string_view binary_container_json(std::string_view bytes, const std::string& path) {
  constexpr std::size_t kHeaderBytes = 12, kChunkHeaderBytes = 8;
  constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON", little-endian
  const auto word = [&](std::size_t at) {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i)
      value |= std::uint32_t{static_cast<unsigned char>(bytes[at + i])} << (8 * i);
    return value;
  };
  if (bytes.size() < kHeaderBytes + kChunkHeaderBytes)
    refuse(path, "a binary glTF (GLB) cut short: its header needs 20 bytes");
  if (word(4) != 2)
    refuse(path, "a binary glTF (GLB) of version " + std::to_string(word(4)) +
                     "; this reader takes glTF 2.0");
  if (word(8) != bytes.size())
    refuse(path, "a binary glTF (GLB) whose header says " + std::to_string(word(8)) +
                     " bytes, but the file holds " + std::to_string(bytes.size()));
  if (word(16) != kJsonChunk || word(12) > bytes.size() - kHeaderBytes - kChunkHeaderBytes)
    refuse(path, "a binary glTF (GLB) whose first chunk is not a whole JSON chunk");
  return bytes.substr(kHeaderBytes + kChunkHeaderBytes, word(12));
}

}  // namespace

void check_gltf_document(std::string_view file_bytes, const std::string& path) {
  const std::string_view text =
      file_bytes.starts_with("glTF") ? binary_container_json(file_bytes, path) : file_bytes;
  const json document = parse_json(text, path);
  Checker(document, path).check();
}

}  // namespace dyncomic
