// Hand-made fixtures of the formats other than BVH, written by the tests
// themselves: .npy bytes, .npz archives (libzip), a 3-joint glTF with its
// buffer, skeleton files; and the malformed corpus of those formats, each
// case with the one-line error it must produce. Used by the library tests
// (tests/motion) and the command-line tests (tests/cli).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <zip.h>

namespace dyncomic::testing {

inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// An .npy file (format 1.0): header for `shape` and `descr`, then `values`
// converted to the descr's type (little-endian "<f4"/"<f8"; anything else
// is written as raw float32 bytes for the type-mismatch cases).
inline std::string npy_bytes(const std::string& shape, const std::vector<double>& values,
                             const std::string& descr = "<f4", bool fortran = false) {
  std::string header = "{'descr': '" + descr +
                       "', 'fortran_order': " + (fortran ? "True" : "False") +
                       ", 'shape': " + shape + ", }";
  // Pad so that magic (6) + version (2) + length (2) + header is a multiple of 64.
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string bytes = "\x93NUMPY";
  bytes += '\x01';
  bytes += '\x00';
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>(header.size() >> 8);
  bytes += header;
  for (double v : values) {
    if (descr == "<f8") {
      char raw[8];
      std::memcpy(raw, &v, 8);
      bytes.append(raw, 8);
    } else {
      const auto f = static_cast<float>(v);
      char raw[4];
      std::memcpy(raw, &f, 4);
      bytes.append(raw, 4);
    }
  }
  return bytes;
}

// `frames` frames of a 3-joint chain (root, middle, tip) walking along x.
inline std::vector<double> chain_positions(int frames, int joints = 3) {
  std::vector<double> values;
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < joints; ++j) {
      values.push_back(0.01 * f);
      values.push_back(0.5 * j);
      values.push_back(0);
    }
  return values;
}

struct ZipEntry {
  std::string name;
  std::string bytes;
};

// An .npz (a zip of .npy entries), deflated at `level` (1 fastest).
inline void write_npz(const std::filesystem::path& path, const std::vector<ZipEntry>& entries,
                      int level = 6) {
  int error = 0;
  zip_t* archive = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  for (const ZipEntry& entry : entries) {
    // libzip reads the data at zip_close: keep a copy alive until then.
    auto* copy = new std::string(entry.bytes);
    zip_source_t* source = zip_source_buffer(archive, copy->data(), copy->size(), 0);
    const zip_int64_t index = zip_file_add(archive, entry.name.c_str(), source, ZIP_FL_OVERWRITE);
    zip_set_file_compression(archive, static_cast<zip_uint64_t>(index), ZIP_CM_DEFLATE,
                             static_cast<zip_uint32_t>(level));
    zip_close(archive);  // write now, so `copy` can go
    delete copy;
    archive = zip_open(path.c_str(), 0, &error);
  }
  zip_close(archive);
}

// A little-endian float32 buffer for the glTF fixture.
inline void append_floats(std::string& buffer, std::initializer_list<float> values) {
  for (float v : values) {
    char raw[4];
    std::memcpy(raw, &v, 4);
    buffer.append(raw, 4);
  }
}

// A skeleton-only glTF 2.0 (no mesh, no skin, as mocap exports are): Hips →
// Spine → Head, 1 unit apart... Hips at (0, 1, 0), Spine 0.5 above it, Head
// 0.3 above that. Animation "Walk" (keys at 0, 0.5, 1 s): Hips moves along x
// to 0, 1, 2; Spine turns 0°, 90°, 180° about z. With `two_animations`, a
// second one, "Idle", holds Hips at x = 5. Writes NAME.gltf and NAME.bin in
// `dir`; returns the .gltf path.
inline std::filesystem::path write_gltf(const std::filesystem::path& dir, const std::string& name,
                                        bool animated = true, bool two_animations = false) {
  std::string bin;
  append_floats(bin, {0.0f, 0.5f, 1.0f});           // 0: times (12 bytes)
  append_floats(bin, {0, 1, 0, 1, 1, 0, 2, 1, 0});  // 12: Hips translations
  const float s = std::sqrt(0.5f);
  append_floats(bin, {0, 0, 0, 1, 0, 0, s, s, 0, 0, 1, 0});  // 48: Spine rotations
  append_floats(bin, {0.0f, 1.0f});                          // 96: Idle times
  append_floats(bin, {5, 1, 0, 5, 1, 0});                    // 104: Idle translations
  write_bytes(dir / (name + ".bin"), bin);
  std::string animations;
  if (animated) {
    animations = R"(, "animations": [{"name": "Walk", "samplers": [)"
                 R"({"input": 0, "output": 1, "interpolation": "LINEAR"},)"
                 R"({"input": 0, "output": 2, "interpolation": "LINEAR"}], "channels": [)"
                 R"({"sampler": 0, "target": {"node": 0, "path": "translation"}},)"
                 R"({"sampler": 1, "target": {"node": 1, "path": "rotation"}}]})";
    if (two_animations) {
      animations +=
          R"(, {"name": "Idle", "samplers": [{"input": 3, "output": 4, "interpolation": "LINEAR"}],)"
          R"( "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]})";
    }
    animations += "]";
  }
  const std::string json =
      R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],)"
      R"( "nodes": [{"name": "Hips", "translation": [0, 1, 0], "children": [1]},)"
      R"( {"name": "Spine", "translation": [0, 0.5, 0], "children": [2]},)"
      R"( {"name": "Head", "translation": [0, 0.3, 0]}],)"
      R"( "buffers": [{"uri": ")" +
      name + R"(.bin", "byteLength": )" + std::to_string(bin.size()) +
      R"(}], "bufferViews": [)"
      R"({"buffer": 0, "byteOffset": 0, "byteLength": 12},)"
      R"({"buffer": 0, "byteOffset": 12, "byteLength": 36},)"
      R"({"buffer": 0, "byteOffset": 48, "byteLength": 48},)"
      R"({"buffer": 0, "byteOffset": 96, "byteLength": 8},)"
      R"({"buffer": 0, "byteOffset": 104, "byteLength": 24}], "accessors": [)"
      R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "SCALAR", "min": [0], "max": [1]},)"
      R"({"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},)"
      R"({"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"},)"
      R"({"bufferView": 3, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},)"
      R"({"bufferView": 4, "componentType": 5126, "count": 2, "type": "VEC3"}])" +
      animations + "}";
  const auto path = dir / (name + ".gltf");
  write_bytes(path, json);
  return path;
}

// An ASCII FBX 7.5 skeleton as Assimp's exporter writes one, cut to what its
// reader needs: "arm" at (1, 2, 3) with "hand" 10 along its x, the arm's
// Lcl Rotation keyed at 0, 1 and 2 s (whole FBX ticks) to the XYZ Euler
// angles `euler` (degrees, x y z per key, R = Rz·Ry·Rx). Returns the path
// of NAME.fbx in `dir`.
inline std::filesystem::path write_ascii_fbx(const std::filesystem::path& dir,
                                             const std::string& name,
                                             const std::array<std::array<double, 3>, 3>& euler) {
  constexpr long long kTicksPerSecond = 46186158000;  // FBX's time unit
  std::string curves, connections;
  for (int axis = 0; axis < 3; ++axis) {
    std::string values;
    for (int k = 0; k < 3; ++k) values += (k ? "," : "") + std::to_string(euler[k][axis]);
    const std::string id = std::to_string(21 + axis);
    curves += "\tAnimationCurve: " + id +
              ", \"AnimCurve::\", \"\" {\n\t\tDefault: 0\n\t\tKeyVer: 4009\n"
              "\t\tKeyTime: *3 {\n\t\t\ta: 0," +
              std::to_string(kTicksPerSecond) + "," + std::to_string(2 * kTicksPerSecond) +
              "\n\t\t}\n\t\tKeyValueFloat: *3 {\n\t\t\ta: " + values + "\n\t\t}\n\t}\n";
    connections += "\tC: \"OP\"," + id + ",20, \"d|" + std::string(1, "XYZ"[axis]) + "\"\n";
  }
  const auto model = [](const char* id, const char* joint, const char* translation) {
    return std::string("\tModel: ") + id + ", \"Model::" + joint +
           "\", \"LimbNode\" {\n\t\tVersion: 232\n\t\tProperties70:  {\n"
           "\t\t\tP: \"Lcl Translation\", \"Lcl Translation\", \"\", \"A\"," +
           translation + "\n\t\t}\n\t}\n";
  };
  const std::string text =
      "; FBX 7.5.0 project file\nFBXHeaderExtension:  {\n\tFBXHeaderVersion: 1003\n"
      "\tFBXVersion: 7500\n}\nObjects:  {\n" +
      model("1", "arm", "1,2,3") + model("2", "hand", "10,0,0") +
      "\tAnimationStack: 10, \"AnimStack::take\", \"\" {\n\t}\n"
      "\tAnimationLayer: 11, \"AnimLayer::\", \"\" {\n\t}\n"
      "\tAnimationCurveNode: 20, \"AnimCurveNode::R\", \"\" {\n\t}\n" +
      curves +
      "}\nConnections:  {\n\tC: \"OO\",1,0\n\tC: \"OO\",2,1\n\tC: \"OO\",11,10\n"
      "\tC: \"OO\",20,11\n\tC: \"OP\",20,1, \"Lcl Rotation\"\n" +
      connections + "}\n";
  const auto path = dir / (name + ".fbx");
  write_bytes(path, text);
  return path;
}

// A skeleton-only Collada 1.4.1 document (nodes of type JOINT, no
// geometry, as rigging tools export a mocap skeleton), metres, y up: Hips
// at (0, 1, 0) with Spine 0.3 above it, turned 90° about z, so that Head
// (0.4 along Spine's y) lies 0.4 along -x; LeftLeg 0.1 right of and 0.9
// below Hips. Animation "Walk": Hips' x goes 0, 0.5, 1, 1.5 at 0, 0.5, 1,
// 1.5 s (linear keys). Returns the path of NAME.dae in `dir`.
inline std::filesystem::path write_collada(const std::filesystem::path& dir,
                                           const std::string& name) {
  const auto source = [](const std::string& id, const std::string& param, const std::string& values,
                         const char* array = "float_array", const char* type = "float") {
    return "<source id=\"" + id + "\"><" + array + " id=\"" + id + "-array\" count=\"4\">" +
           values + "</" + array + "><technique_common><accessor source=\"#" + id +
           "-array\" count=\"4\" stride=\"1\"><param name=\"" + param + "\" type=\"" + type +
           "\"/></accessor></technique_common></source>\n";
  };
  const std::string document =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
      "<asset><unit name=\"meter\" meter=\"1\"/><up_axis>Y_UP</up_axis></asset>\n"
      "<library_animations><animation id=\"Hips-anim\" name=\"Walk\">\n" +
      source("Hips-time", "TIME", "0 0.5 1 1.5") + source("Hips-x", "X", "0 0.5 1 1.5") +
      source("Hips-interp", "INTERPOLATION", "LINEAR LINEAR LINEAR LINEAR", "Name_array", "name") +
      "<sampler id=\"Hips-sampler\"><input semantic=\"INPUT\" source=\"#Hips-time\"/>"
      "<input semantic=\"OUTPUT\" source=\"#Hips-x\"/>"
      "<input semantic=\"INTERPOLATION\" source=\"#Hips-interp\"/></sampler>\n"
      "<channel source=\"#Hips-sampler\" target=\"Hips/location.X\"/>\n"
      "</animation></library_animations>\n"
      "<library_visual_scenes><visual_scene id=\"Scene\" name=\"Scene\">\n"
      "<node id=\"Hips\" sid=\"Hips\" name=\"Hips\" type=\"JOINT\">"
      "<translate sid=\"location\">0 1 0</translate>\n"
      " <node id=\"Spine\" sid=\"Spine\" name=\"Spine\" type=\"JOINT\">"
      "<translate sid=\"location\">0 0.3 0</translate><rotate sid=\"rotationZ\">0 0 1 90</rotate>\n"
      "  <node id=\"Head\" sid=\"Head\" name=\"Head\" type=\"JOINT\">"
      "<translate sid=\"location\">0 0.4 0</translate></node>\n"
      " </node>\n"
      " <node id=\"LeftLeg\" sid=\"LeftLeg\" name=\"LeftLeg\" type=\"JOINT\">"
      "<translate sid=\"location\">0.1 -0.9 0</translate></node>\n"
      "</node>\n"
      "</visual_scene></library_visual_scenes>\n"
      "<scene><instance_visual_scene url=\"#Scene\"/></scene>\n"
      "</COLLADA>\n";
  const auto path = dir / (name + ".dae");
  write_bytes(path, document);
  return path;
}

// A malformed input of a format other than BVH and the one line it must
// give: "<error_file><where>: <message>", where error_file is the motion
// (or `error_in`, a file beside it) and `where` is "" or ":line:col".
struct FormatCase {
  std::string name;
  std::string file;                  // the motion's file name in the case's folder
  std::vector<std::string> options;  // more options, e.g. {"--skeleton", "humanml3d"}
  std::string error_in;              // "" = the motion file, else a file in the folder
  std::string where;                 // ":line:col" for located errors, else ""
  std::string message;
};

// Writes every case's files into `dir` and returns the cases.
inline std::vector<FormatCase> format_malformed_cases(const std::filesystem::path& dir) {
  std::vector<FormatCase> cases;
  const std::vector<std::string> humanml = {"--skeleton", "humanml3d"};
  const std::vector<std::string> three = {"--skeleton", (dir / "three.json").string(), "--fps",
                                          "30"};
  write_bytes(dir / "three.json",
              R"({"joints": ["root", "middle", "tip"], "parents": [-1, 0, 1]})");
  auto add = [&](std::string name, std::string file, std::string bytes,
                 std::vector<std::string> options, std::string message) {
    write_bytes(dir / file, bytes);
    cases.push_back(
        {std::move(name), std::move(file), std::move(options), "", "", std::move(message)});
  };
  const std::string good = npy_bytes("(4, 3, 3)", chain_positions(4));

  // .npy
  add("npy_truncated_data", "truncated.npy", good.substr(0, good.size() - 10), three,
      "truncated: shape (4, 3, 3) needs 144 bytes of data, the file holds 134 bytes");
  add("npy_truncated_header", "cut_header.npy", good.substr(0, 40), three,
      "truncated: the .npy header is cut short");
  add("npy_not_numpy", "text.npy", "frame,x,y,z\n0,1,2,3\n", three,
      "not a NumPy .npy file (no \\x93NUMPY magic string at its start)");
  add("npy_empty", "empty.npy", "", three, "not a NumPy .npy file: 0 bytes is too short");
  add("npy_wrong_shape", "pairs.npy", npy_bytes("(4, 3, 2)", std::vector<double>(24, 0.0)), three,
      "the array has shape (4, 3, 2); expected (frames, joints, 3) joint positions with at "
      "least one frame");
  add("npy_two_dimensions", "flat.npy", npy_bytes("(4, 9)", std::vector<double>(36, 0.0)), three,
      "the array has shape (4, 9); expected (frames, joints, 3) joint positions with at least "
      "one frame");
  add("npy_no_frames", "none.npy", npy_bytes("(0, 3, 3)", {}), three,
      "the array has shape (0, 3, 3); expected (frames, joints, 3) joint positions with at "
      "least one frame");
  add("npy_integers", "ints.npy", npy_bytes("(4, 3, 3)", chain_positions(4), "<i4"), three,
      "the array holds '<i4' values; expected float32 or float64");
  add("npy_fortran_order", "fortran.npy", npy_bytes("(4, 3, 3)", chain_positions(4), "<f4", true),
      three, "the array is in Fortran order; expected C order (numpy.ascontiguousarray)");
  {
    std::vector<double> values = chain_positions(4);
    values[3 * 3 * 2 + 3 + 1] = std::nan("");
    add("npy_nan", "nan.npy", npy_bytes("(4, 3, 3)", values), three,
        "frame 2, joint 1: value out of range: nan");
    values[3 * 3 * 2 + 3 + 1] = INFINITY;
    add("npy_infinite", "inf.npy", npy_bytes("(4, 3, 3)", values, "<f8"), three,
        "frame 2, joint 1: value out of range: inf");
  }
  {
    std::string bad = good;
    bad.replace(bad.find("'shape'"), 7, "'shapes'");
    add("npy_header_garbled", "garbled.npy", bad, three,
        "the .npy header is not a dictionary with a shape");
    std::string version = good;
    version[6] = '\x09';
    add("npy_unknown_version", "v9.npy", version, three,
        "NumPy .npy format version 9.0 is not one this reader knows (1.0, 2.0, 3.0)");
  }
  add("npy_huge_declared_shape", "huge.npy", npy_bytes("(4000000000, 22, 3)", {}), humanml,
      "too large: an array of shape (4000000000, 22, 3) exceeds the limit of 1.5 GiB");

  // .npz
  add("npz_not_a_zip", "text.npz", "PK but not really a zip archive", three,
      "not a NumPy .npz archive (libzip: Not a zip archive)");
  {
    write_npz(dir / "bomb.npz",
              {{"motion.npy", npy_bytes("(2000000, 3, 3)", {}) + std::string(2000000 * 36, '\0')}},
              1);
    cases.push_back({"npz_zip_bomb", "bomb.npz", three, "", " (motion)",
                     "refused as a zip bomb: 306.8 KiB inflate to 68.66 MiB, more than 100 times "
                     "(no array of positions compresses so well)"});
    write_npz(dir / "labels.npz", {{"labels.npy", npy_bytes("(4,)", {1, 2, 3, 4})},
                                   {"lengths.npy", npy_bytes("(1, 2)", {4, 4})}});
    cases.push_back({"npz_no_positions", "labels.npz", three, "", "",
                     "the archive holds no (frames, joints, 3) array of positions (it holds: "
                     "labels, lengths)"});
    write_npz(dir / "ok.npz", {{"motion.npy", good}});
    std::ifstream in(dir / "ok.npz", std::ios::binary);
    const std::string zip((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    add("npz_truncated", "cut.npz", zip.substr(0, zip.size() / 2), three,
        "not a NumPy .npz archive (libzip: Not a zip archive)");
  }

  // Skeleton files
  auto skeleton_case = [&](std::string name, std::string json, std::string where,
                           std::string message) {
    const std::string file = name + ".json";
    write_bytes(dir / file, json);
    write_bytes(dir / (name + ".npy"), good);
    cases.push_back({name,
                     name + ".npy",
                     {"--skeleton", (dir / file).string(), "--fps", "30"},
                     file,
                     std::move(where),
                     std::move(message)});
  };
  skeleton_case("skeleton_cycle", R"({"joints": ["a", "b", "c"], "parents": [-1, 2, 1]})", "",
                "parents form a cycle: 'b' -> 'c' -> 'b'");
  skeleton_case("skeleton_parent_out_of_range",
                R"({"joints": ["a", "b", "c"], "parents": [-1, 0, 7]})", "",
                "parents[2] is 7: expected -1 or a joint index from 0 to 2");
  skeleton_case("skeleton_counts_differ", R"({"joints": ["a", "b", "c"], "parents": [-1, 0]})", "",
                "3 joints but 2 parents: expected one parent per joint");
  skeleton_case("skeleton_not_json", "{\"joints\": [\"a\", \"b\"\n \"parents\": [-1, 0]}", ":2:10",
                "not valid JSON: syntax error while parsing array - unexpected string literal; "
                "expected ']'");
  skeleton_case("skeleton_bad_fps",
                R"({"joints": ["a", "b", "c"], "parents": [-1, 0, 1], "fps": 0})", "",
                "\"fps\" must be a positive number");

  // glTF
  write_gltf(dir, "still", /*animated=*/false);
  cases.push_back({"gltf_without_animation",
                   "still.gltf",
                   {},
                   "",
                   "",
                   "the file holds no animation and no skin: no skeleton to read"});
  write_gltf(dir, "nobuffer");
  std::filesystem::remove(dir / "nobuffer.bin");
  cases.push_back({"gltf_missing_buffer",
                   "nobuffer.gltf",
                   {},
                   "",
                   "",
                   "Assimp cannot read it: GLTF: could not open referenced file \"nobuffer.bin\""});
  // Found by fuzzing: properties the specification requires, missing or
  // out of range, made Assimp dereference null or read uninitialised memory.
  {
    const std::string valid = read_bytes(write_gltf(dir, "mutable"));
    const auto mutated = [&](std::string_view from, std::string_view to) {
      std::string text = valid;
      text.replace(text.find(from), from.size(), to);
      return text;
    };
    add("gltf_channel_without_target", "no_target.gltf",
        mutated(R"({"sampler": 1, "target": {"node": 1, "path": "rotation"}})",
                R"({"sampler": 1})"),
        {}, "not a valid glTF 2.0 document: animations[0].channels[1]: 'target' is missing");
    add("gltf_target_without_node", "no_node.gltf",
        mutated(R"("target": {"node": 1, "path": "rotation"})",
                R"("target": {"path": "rotation"})"),
        {}, "not a valid glTF 2.0 document: animations[0].channels[1].target: 'node' is missing");
    add("gltf_key_times_not_float", "int_times.gltf",
        mutated(R"("componentType": 5126, "count": 3, "type": "SCALAR")",
                R"("componentType": 5125, "count": 3, "type": "SCALAR")"),
        {},
        "not a valid glTF 2.0 document: animations[0].samplers[0].input: is not an accessor of "
        "float scalars (the key times)");
    add("gltf_accessor_without_component_type", "no_type.gltf",
        mutated(R"("componentType": 5126, )", ""), {},
        "not a valid glTF 2.0 document: accessors[0]: 'componentType' is missing");
    add("gltf_child_out_of_range", "child.gltf",
        mutated(R"("children": [2])", R"("children": [7])"), {},
        "not a valid glTF 2.0 document: nodes[1].children[0]: is not the index of one of the "
        "nodes");
    add("gltf_sampler_output_out_of_range", "output.gltf",
        mutated(R"("input": 0, "output": 2)", R"("input": 0, "output": 9)"), {},
        "not a valid glTF 2.0 document: animations[0].samplers[1].output: is not the index of one "
        "of the accessors");
  }
  add("gltf_not_json", "broken.gltf", "{\"asset\": {\"version\": \"2.0\"", {}, "");
  cases.back().where = ":1:28";
  cases.back().message =
      "not valid JSON: syntax error while parsing object - unexpected end of input; expected '}'";
  add("glb_garbage", "garbage.glb",
      std::string("glTF\x02\x00\x00\x00\xff\xff\xff\x7f", 12) + std::string(64, 'x'), {},
      "a binary glTF (GLB) whose header says 2147483647 bytes, but the file holds 76");
  add("glb_cut_short", "short.glb", std::string("glTF\x02\x00\x00\x00", 8), {},
      "a binary glTF (GLB) cut short: its header needs 20 bytes");
  // Found by fuzzing: text that starts "glTF" went to Assimp's glTF 1.0
  // container reader, which read past its end.
  add("glb_version_1", "old.gltf", "glTFs\": {\"reavertexarray (attrib5AAAAAhannels\"", {},
      "a binary glTF (GLB) of version 540680819; this reader takes glTF 2.0");
  // FBX
  add("fbx_without_nodes", "empty.fbx",
      "; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n\tFBXHeaderVersion: 1003\n}\n", {},
      "Assimp cannot read it: FBX-Parser (TOK_KEY, line 2, col 19) did not find required "
      "element \"FBXVersion\"");
  add("fbx_binary_garbage", "garbage.fbx",
      std::string("Kaydara FBX Binary  \x00\x1a\x00\xe8\x1c\x00\x00", 27) + std::string(40, '\xff'),
      {}, "Assimp cannot read it: FBX-Tokenize (offset 0x1f) block offset is out of range");
  // Collada
  add("dae_not_xml", "broken.dae", "<?xml version=\"1.0\"?>\n<COLLADA><library_nodes>", {},
      "Assimp cannot read it: Unable to read file, malformed XML");
  // poses JSON
  add("poses_json_without_parents", "old.json",
      R"({"frame_time": 0.1, "joints": ["a"], "positions": [[[0, 0, 0]]]})", {},
      "expected \"parents\": a list of parent indices (-1 for a root), one per joint (older "
      "versions of dyncomic did not write it)");
  add("poses_json_short_frame", "short.json",
      R"({"frame_time": 0.1, "joints": ["a", "b"], "parents": [-1, 0], "positions": [[[0, 0, 0], [0, 1, 0]], [[0, 0, 0]]]})",
      {}, "positions[1]: expected 2 positions, one per joint");
  add("poses_json_nan_text", "nan.json",
      "{\"frame_time\": 0.1, \"joints\": [\"a\"], \"parents\": [-1],\n \"positions\": [[[NaN, 0, "
      "0]]]}",
      {}, "");
  cases.back().where = ":2:18";
  cases.back().message =
      "not valid JSON: syntax error while parsing value - invalid literal; last read: "
      "'\"positions\": [[[N'";
  // Found by fuzzing: a number beyond a double's range escaped as
  // nlohmann's out_of_range.
  add("poses_json_number_overflow", "huge.json",
      "{\"frame_time\": 0.1,\n \"joints\": [\"a\"], \"parents\": [-1], \"positions\": [[[1e3084, "
      "0, 0]]]}",
      {}, "");
  cases.back().where = ":2:52";
  cases.back().message = "not valid JSON: number out of range: 1e3084";
  return cases;
}

}  // namespace dyncomic::testing
