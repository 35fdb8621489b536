// The malformed-BVH corpus: each case is a small file that is wrong in one
// way, with the one-line error it must produce (line, column, message).
// Used by the reader test (library) and by the CLI test (exit code, stderr).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace dyncomic::testing {

// A valid two-joint, two-frame file every case starts from. Line numbers:
//  1 HIERARCHY          7 {                        13 }
//  2 ROOT Hips          8 OFFSET 0 10 0            14 }
//  3 {                  9 CHANNELS 3 ...           15 }
//  4 OFFSET 0 0 0      10 End Site                 16 MOTION
//  5 CHANNELS 6 ...    11 {                        17 Frames: 2
//  6 JOINT Chest       12 OFFSET 0 5 0             18 Frame Time: 0.033333
//                                                  19, 20: the two frames
inline const std::string kValidBvh =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Chest\n"
    "  {\n"
    "    OFFSET 0 10 0\n"
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 5 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.033333\n"
    "0 0 0 0 0 0 0 0 0\n"
    "1 0 0 0 0 0 0 90 0\n";

// kValidBvh with the first occurrence of `from` replaced by `to`. A `from`
// that kValidBvh does not hold is a mistake in the test, never the valid
// file unchanged (which would let a case pass for the wrong reason).
inline std::string valid_with(const std::string& from, const std::string& to) {
  std::string text = kValidBvh;
  const auto at = text.find(from);
  if (at == std::string::npos)
    throw std::logic_error("valid_with: the valid file holds no '" + from + "'");
  text.replace(at, from.size(), to);
  return text;
}

struct MalformedCase {
  const char* name;
  std::string text;
  int line;
  int column;           // 0 when the message names only the line
  std::string message;  // the message after "file:line[:col]: "
  // The reader option that would read the file anyway (InputError's remedy
  // field), or empty; the command line names its option after the message.
  std::string remedy_field = {};
};

inline std::vector<MalformedCase> malformed_cases() {
  return {
      {"empty_file", "", 1, 1, "empty file: expected 'HIERARCHY'"},
      {"blank_file", "\n\n  \n", 4, 1, "empty file: expected 'HIERARCHY'"},
      {"no_hierarchy_keyword", valid_with("HIERARCHY\n", ""), 1, 1,
       "expected 'HIERARCHY' at the start of a BVH file, found 'ROOT'"},
      {"binary_garbage",
       std::string("\x7f"
                   "ELF\x02\x01\x01",
                   7) +
           std::string(8, '\0'),
       1, 1,
       "expected 'HIERARCHY' at the start of a BVH file, found '?ELF" + std::string(11, '?') + "'"},
      {"no_root", "HIERARCHY\nMOTION\nFrames: 1\nFrame Time: 0.1\n", 2, 1,
       "expected 'ROOT' before 'MOTION'"},
      {"no_motion_section", kValidBvh.substr(0, kValidBvh.find("MOTION")), 16, 0,
       "unexpected end of file: expected 'MOTION' after the hierarchy"},
      {"unclosed_joint", kValidBvh.substr(0, kValidBvh.find("  }\n}\nMOTION")), 14, 0,
       "unexpected end of file: joint 'Chest' is not closed with '}'"},
      {"missing_open_brace", valid_with("  JOINT Chest\n  {\n", "  JOINT Chest\n"), 7, 5,
       "expected '{' after joint 'Chest', found 'OFFSET'"},
      {"joint_without_name", valid_with("JOINT Chest", "JOINT"), 6, 8,
       "expected a joint name after 'JOINT'"},
      {"root_inside_joint", valid_with("JOINT Chest", "ROOT Chest"), 6, 3,
       "ROOT inside joint 'Hips' (missing '}'?)"},
      {"unknown_keyword", valid_with("    OFFSET 0 10 0\n", "    OFFSET 0 10 0\n    SCALE 1 1 1\n"),
       9, 5, "expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint 'Chest', found 'SCALE'"},
      {"end_without_site", valid_with("End Site", "End Sight"), 10, 9,
       "expected 'Site' after 'End'"},
      {"channels_in_end_site",
       valid_with("      OFFSET 0 5 0\n", "      OFFSET 0 5 0\n      CHANNELS 0\n"), 13, 7,
       "an End Site has no CHANNELS"},
      {"missing_offset", valid_with("    OFFSET 0 10 0\n", ""), 13, 3,
       "joint 'Chest' has no OFFSET"},
      {"second_offset", valid_with("    OFFSET 0 10 0\n", "    OFFSET 0 10 0\n    OFFSET 0 1 0\n"),
       9, 5, "second OFFSET in joint 'Chest'"},
      {"offset_not_a_number", valid_with("OFFSET 0 10 0", "OFFSET 0 ten 0"), 8, 14,
       "expected a number in OFFSET, found 'ten'"},
      {"offset_too_short", valid_with("OFFSET 0 10 0", "OFFSET 0 10"), 9, 5,
       "expected a number in OFFSET, found 'CHANNELS'"},
      {"offset_not_finite", valid_with("OFFSET 0 10 0", "OFFSET 0 inf 0"), 8, 14,
       "value out of range in OFFSET: 'inf'"},
      {"channel_count_too_large", valid_with("CHANNELS 3 Zrotation", "CHANNELS 7 Zrotation"), 9, 14,
       "expected a channel count from 0 to 6 after CHANNELS, found '7'"},
      {"channel_count_not_a_number", valid_with("CHANNELS 3 Zrotation", "CHANNELS three Zrotation"),
       9, 14, "expected a channel count from 0 to 6 after CHANNELS, found 'three'"},
      {"channel_count_larger_than_list",
       valid_with("CHANNELS 3 Zrotation Xrotation Yrotation",
                  "CHANNELS 4 Zrotation Xrotation Yrotation"),
       10, 5,
       "CHANNELS 4 lists 3 channel names, then 'End' (expected Xposition, Yposition, "
       "Zposition, Xrotation, Yrotation or Zrotation)"},
      {"bad_channel_name",
       valid_with("Zrotation Xrotation Yrotation\n    End",
                  "Zrotation Wrotation Yrotation\n    End"),
       9, 26,
       "CHANNELS 3 lists 1 channel name, then 'Wrotation' (expected Xposition, Yposition, "
       "Zposition, Xrotation, Yrotation or Zrotation)"},
      {"second_channels", valid_with("    End Site", "    CHANNELS 0\n    End Site"), 10, 5,
       "second CHANNELS in joint 'Chest'"},
      {"stray_brace_after_root", valid_with("}\nMOTION", "}\n}\nMOTION"), 16, 1,
       "expected 'ROOT' or 'MOTION', found '}'"},
      {"frames_keyword_missing", valid_with("Frames: 2", "Frame: 2"), 17, 1,
       "expected 'Frames:' after MOTION, found 'Frame:'"},
      {"frame_count_negative", valid_with("Frames: 2", "Frames: -2"), 17, 9,
       "expected a frame count after 'Frames:', found '-2'"},
      {"frame_count_out_of_range", valid_with("Frames: 2", "Frames: 99999999999"), 17, 9,
       "frame count '99999999999' is out of range"},
      {"frame_time_missing", valid_with("Frame Time: 0.033333", "Frame Rate: 30"), 18, 7,
       "expected 'Frame Time:', found 'Frame Rate:'"},
      {"frame_time_zero", valid_with("Frame Time: 0.033333", "Frame Time: 0"), 18, 13,
       "frame time must be positive, found '0'; give the frame rate to read the file anyway",
       "fps"},
      {"frame_time_negative", valid_with("Frame Time: 0.033333", "Frame Time: -0.03"), 18, 13,
       "frame time must be positive, found '-0.03'; give the frame rate to read the file anyway",
       "fps"},
      {"frame_time_nan", valid_with("Frame Time: 0.033333", "Frame Time: nan"), 18, 13,
       "frame time must be positive, found 'nan'; give the frame rate to read the file anyway",
       "fps"},
      {"frame_time_absurd", valid_with("Frame Time: 0.033333", "Frame Time: 1e6"), 18, 13,
       "frame time '1e6' is out of range (at most 60 seconds); give the frame rate to read the "
       "file "
       "anyway",
       "fps"},
      {"text_after_frame_time", valid_with("Frame Time: 0.033333", "Frame Time: 0.033333 fps"), 18,
       22, "unexpected 'fps' after the frame time"},
      {"frame_line_too_short", valid_with("1 0 0 0 0 0 0 90 0", "1 0 0 0 0 0 0 90"), 20, 0,
       "frame line has 8 values, expected 9 (one per channel)"},
      {"frame_value_not_a_number", valid_with("1 0 0 0 0 0 0 90 0", "1 0 abc 0 0 0 0 90 0"), 20, 5,
       "expected a number, found 'abc'"},
      {"frame_value_with_garbage", valid_with("1 0 0 0 0 0 0 90 0", "1 0 0 0 0 0 0 90x 0"), 20, 15,
       "expected a number, found '90x'"},
      // Split over two lines: only Assimp, which reads values as one stream, accepts it.
      {"frame_values_split_over_lines", valid_with("1 0 0 0 0 0 0 90 0", "1 0 0 0 0\n0 0 90 0"), 20,
       0, "frame line has 5 values, expected 9 (one per channel)"},
  };
}

// A file that other readers (at least two of Assimp, Blender and three.js)
// load, read with a warning where its data may be off: the text, the one
// warning it gives (after "file:"), and the frames kept.
struct VariantCase {
  const char* name;
  std::string text;
  std::string warning;  // "line[:col]: warning: ..."
  int frames;           // frames read
  double fps = 0;       // the frame rate given with the request (0: none)
};

inline std::vector<VariantCase> bvh_variant_cases() {
  return {
      // A real capture from another source declares 3069 frames and holds 3070.
      {"one_frame_line_more_than_declared", kValidBvh + "2 0 0 0 0 0 0 0 0\n",
       "21: warning: 1 frame line more than 'Frames: 2' (line 17) declares; keeping the 2 "
       "declared frames",
       2},
      {"three_frame_lines_more_than_declared",
       kValidBvh + "2 0 0 0 0 0 0 0 0\n\n3 0 0 0 0 0 0 0 0\n4 0 0 0 0 0 0 0 0\n",
       "21: warning: 3 frame lines more than 'Frames: 2' (line 17) declares; keeping the 2 "
       "declared frames",
       2},
      {"trailing_garbage", kValidBvh + "this is not a frame\n",
       "21: warning: text after the last of the 2 frames 'Frames: 2' (line 17) is ignored: "
       "'this is not a frame'",
       2},
      {"frame_line_then_garbage", kValidBvh + "2 0 0 0 0 0 0 0 0\n1 2 x\n",
       "22: warning: text after the last of the 2 frames 'Frames: 2' (line 17) is ignored: "
       "'1 2 x' (after 1 more frame line)",
       2},
      {"no_final_newline", kValidBvh.substr(0, kValidBvh.size() - 1),
       "20: warning: the file does not end with a line end: its last frame may be cut short", 2},
      {"frame_time_zero_with_fps", valid_with("Frame Time: 0.033333", "Frame Time: 0"),
       "18:13: warning: frame time '0' is not usable; using the frame rate given (30 fps)", 2, 30},
      {"frame_time_negative_with_fps", valid_with("Frame Time: 0.033333", "Frame Time: -1"),
       "18:13: warning: frame time '-1' is not usable; using the frame rate given (25 fps)", 2, 25},
      {"frame_line_too_long", valid_with("1 0 0 0 0 0 0 90 0", "1 0 0 0 0 0 0 90 0 7"),
       "20: warning: frame line has 10 values, more than the 9 the CHANNELS declare; keeping "
       "the first 9",
       2},
      {"frame_value_nan", valid_with("1 0 0 0 0 0 0 90 0", "1 0 0 nan 0 0 0 90 0"),
       "20:7: warning: value out of range: 'nan'; replaced by its channel's value in the frame "
       "before",
       2},
      {"frame_values_infinite_and_overflowing",
       valid_with("1 0 0 0 0 0 0 90 0", "1 0 0 0 -inf 1e400 0 90 0"),
       "20:9: warning: value out of range: '-inf' (2 such values); replaced by its channel's "
       "value in the frame before",
       2},
      {"frame_value_absurd", valid_with("1 0 0 0 0 0 0 90 0", "1 0 0 0 0 0 0 9e12 0"),
       "20:15: warning: value out of range: '9e12'; replaced by its channel's value in the "
       "frame before",
       2},
      {"channel_listed_twice",
       valid_with("Zrotation Xrotation Yrotation\n    End",
                  "Zrotation Zrotation Yrotation\n    End"),
       "9:26: warning: channel 'Zrotation' listed twice in joint 'Chest': both apply, in the "
       "order listed",
       2},
      {"frame_count_fractional", valid_with("Frames: 2", "Frames: 2.5"),
       "17:9: warning: frame count '2.5' is not a whole number; reading it as 2", 2},
  };
}

// A skeleton-only file (`Frames: 0`, as rigging tools export a rest pose).
inline const std::string kSkeletonOnlyBvh =
    valid_with("Frames: 2", "Frames: 0").substr(0, kValidBvh.find("0 0 0 0 0 0 0 0 0"));

}  // namespace dyncomic::testing
