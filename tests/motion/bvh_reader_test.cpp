#include "dyncomic/motion/bvh_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <unistd.h>

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"
#include "dyncomic/motion/frame_sampling.h"
#include "dyncomic/motion/limits.h"

#include "motion/malformed_cases.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;
using testing::kValidBvh;
using testing::valid_with;

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
    text.replace(at, from.size(), to);
  return text;
}

TEST(BvhReader, ReadsTheHierarchyAndFrames) {
  const Motion motion = read_bvh(kValidBvh, "valid.bvh");
  EXPECT_EQ(motion.source, "valid.bvh");
  ASSERT_EQ(motion.skeleton.joint_count(), 3);
  const auto& joints = motion.skeleton.joints;
  EXPECT_EQ(joints[0].name, "Hips");
  EXPECT_EQ(joints[0].parent, -1);
  EXPECT_EQ(joints[0].channels.size(), 6u);
  EXPECT_EQ(joints[0].channels[3], Channel::kZrotation);
  EXPECT_EQ(joints[1].name, "Chest");
  EXPECT_EQ(joints[1].parent, 0);
  EXPECT_EQ(joints[1].first_channel, 6);
  EXPECT_EQ(joints[1].offset, Eigen::Vector3d(0, 10, 0));
  EXPECT_EQ(joints[1].line, 6);
  EXPECT_TRUE(joints[2].is_end_site);
  EXPECT_EQ(joints[2].name, "End Site");
  EXPECT_EQ(joints[2].parent, 1);
  EXPECT_EQ(motion.skeleton.channel_count, 9);
  EXPECT_EQ(motion.frame_count, 2);
  EXPECT_DOUBLE_EQ(motion.frame_time, 0.033333);
  ASSERT_EQ(motion.channel_values.size(), 18u);
  EXPECT_EQ(motion.frame(1)[0], 1.0);
  EXPECT_EQ(motion.frame(1)[7], 90.0);
}

// Every variant a real file may use reads to the same motion as kValidBvh.
TEST(BvhReader, AcceptsTheFormatAsFoundInTheWild) {
  struct Variant {
    const char* name;
    std::string text;
  };
  const std::vector<Variant> variants = {
      {"crlf", replace_all(kValidBvh, "\n", "\r\n")},
      {"lone_cr", replace_all(kValidBvh, "\n", "\r")},
      {"tabs", replace_all(kValidBvh, "  ", "\t")},
      {"blank_lines", replace_all(kValidBvh, "\n", "\n\n  \n")},
      {"utf8_bom", "\xEF\xBB\xBF" + kValidBvh},
      {"frames_followed_by_tabs", valid_with("Frames: 2", "Frames:\t\t2")},
      {"frames_colon_apart", valid_with("Frames: 2", "Frames : 2")},
      {"end_site_upper_case", valid_with("End Site", "END SITE")},
      {"end_site_lower_case", valid_with("End Site", "end site")},
      {"keywords_any_case", valid_with("ROOT Hips", "root Hips")},
      {"brace_on_joint_line", valid_with("JOINT Chest\n  {", "JOINT Chest {")},
      {"brace_and_offset_on_one_line", valid_with("{\n    OFFSET 0 10 0", "{ OFFSET 0 10 0")},
      {"leading_dot_and_exponent", valid_with("Frame Time: 0.033333", "Frame Time: .033333")},
      {"plus_signs_and_exponents",
       valid_with("1 0 0 0 0 0 0 90 0", "+1 0E0 0.0e+00 -0 0 0 0 9.0E1 1.2E-16")},
      {"trailing_spaces", replace_all(kValidBvh, "\n", " \t\n")},
      {"no_final_newline", kValidBvh.substr(0, kValidBvh.size() - 1)},
  };
  const Motion expected = read_bvh(kValidBvh, "valid.bvh");
  for (const auto& variant : variants) {
    SCOPED_TRACE(variant.name);
    const Motion motion = read_bvh(variant.text, "variant.bvh");
    ASSERT_EQ(motion.skeleton.joint_count(), 3);
    EXPECT_EQ(motion.skeleton.joints[1].name, "Chest");
    EXPECT_EQ(motion.skeleton.joints[1].offset, expected.skeleton.joints[1].offset);
    EXPECT_EQ(motion.frame_count, 2);
    ASSERT_EQ(motion.channel_values.size(), expected.channel_values.size());
    for (std::size_t i = 0; i < motion.channel_values.size(); ++i)
      EXPECT_NEAR(motion.channel_values[i], expected.channel_values[i], 1e-12) << i;
  }
}

TEST(BvhReader, KeepsJointNamesWithSpaces) {
  const Motion motion = read_bvh(valid_with("JOINT Chest", "JOINT Upper  Chest 2"), "f.bvh");
  EXPECT_EQ(motion.skeleton.joints[1].name, "Upper  Chest 2");
  const Motion braced = read_bvh(valid_with("JOINT Chest\n  {", "JOINT Upper Chest{"), "f.bvh");
  EXPECT_EQ(braced.skeleton.joints[1].name, "Upper Chest");
}

// Without channels a frame is an empty line: the frames are the lines after
// the frame time, at most the declared count, never more than the file holds.
TEST(BvhReader, FramesWithoutChannelsAreTheLinesThatHoldThem) {
  const std::string head =
      "HIERARCHY\nROOT R\n{\n OFFSET 0 0 0\n End Site\n {\n  OFFSET 0 1 0\n }\n}\n"
      "MOTION\nFrames: 3\nFrame Time: 0.1\n";
  EXPECT_EQ(read_bvh(head + "\n\n\n", "f.bvh").frame_count, 3);
  EXPECT_EQ(read_bvh(head + "\n\n\n\n\n", "f.bvh").frame_count, 3);
  std::vector<std::string> warnings;
  EXPECT_EQ(read_bvh(head + "\n", "f.bvh", &warnings).frame_count, 1);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "f.bvh:13: warning: the file ends after 1 of the 3 frames declared (no channels: a "
            "frame is an empty line); keeping 1");
  warnings.clear();
  EXPECT_EQ(read_bvh(head, "f.bvh", &warnings).frame_count, 0);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("f.bvh:11: warning: the file ends after 0 of the 3 frames", 0), 0u)
      << warnings[0];
}

TEST(BvhReader, ReadsAnyChannelCountAndOrderOnAnyJoint) {
  // Position channels on a child joint, rotations in another order, a joint
  // with no channels at all.
  const std::string text =
      "HIERARCHY\nROOT A\n{\n OFFSET 1 2 3\n CHANNELS 3 Yrotation Xrotation Zrotation\n"
      " JOINT B\n {\n  OFFSET 0 1 0\n  CHANNELS 6 Zrotation Xposition Yrotation Yposition "
      "Xrotation Zposition\n"
      "  JOINT C\n  {\n   OFFSET 0 1 0\n   CHANNELS 0\n   End Site\n   {\n    OFFSET 0 1 0\n   }\n "
      " }\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.01\n1 2 3 4 5 6 7 8 9\n";
  const Motion motion = read_bvh(text, "f.bvh");
  ASSERT_EQ(motion.skeleton.joint_count(), 4);
  EXPECT_EQ(motion.skeleton.joints[0].channels,
            (std::vector<Channel>{Channel::kYrotation, Channel::kXrotation, Channel::kZrotation}));
  EXPECT_EQ(motion.skeleton.joints[1].channels[1], Channel::kXposition);
  EXPECT_EQ(motion.skeleton.joints[1].first_channel, 3);
  EXPECT_TRUE(motion.skeleton.joints[2].channels.empty());
  EXPECT_EQ(motion.skeleton.joints[2].first_channel, 9);
  EXPECT_EQ(motion.skeleton.channel_count, 9);
}

TEST(BvhReader, ReadsSeveralRootsAsSeveralSubjects) {
  const std::string hierarchy = kValidBvh.substr(0, kValidBvh.find("MOTION"));
  const std::string second = hierarchy.substr(hierarchy.find("ROOT"));
  const std::string text = hierarchy + replace_all(second, "Hips", "Hips2") +
                           "MOTION\nFrames: 1\nFrame Time: 0.5\n" + std::string(35, ' ') +
                           "0 0 0 0 0 0 0 0 0 1 1 1 1 1 1 1 1 1\n";
  const Motion motion = read_bvh(text, "two.bvh");
  ASSERT_EQ(motion.skeleton.joint_count(), 6);
  EXPECT_EQ(motion.skeleton.joints[3].name, "Hips2");
  EXPECT_EQ(motion.skeleton.joints[3].parent, -1);
  EXPECT_EQ(motion.skeleton.joints[4].parent, 3);
  EXPECT_EQ(motion.skeleton.joints[3].first_channel, 9);
  EXPECT_EQ(motion.skeleton.channel_count, 18);
}

TEST(BvhReader, KeepsTheCompleteFramesOfATruncatedFileAndWarns) {
  const std::string text = valid_with("Frames: 2", "Frames: 5");
  std::vector<std::string> warnings;
  const Motion motion = read_bvh(text, "short.bvh", &warnings);
  EXPECT_EQ(motion.frame_count, 2);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "short.bvh:20: warning: the file ends after 2 of the 5 frames declared; keeping the "
            "complete frames");
}

TEST(BvhReader, AHugeDeclaredFrameCountAllocatesOnlyWhatIsPresent) {
  const std::string text = valid_with("Frames: 2", "Frames: 2147483647");
  std::vector<std::string> warnings;
  const Motion motion = read_bvh(text, "lying.bvh", &warnings);
  EXPECT_EQ(motion.frame_count, 2);
  EXPECT_LE(motion.channel_values.capacity(), 64u);
  EXPECT_EQ(warnings.size(), 1u);
}

TEST(BvhReader, ReadsDeeplyNestedJointsWithoutRecursion) {
  // As deep as a motion may be (kMaxJoints, end sites included): a chain of
  // joints, each inside the one before.
  constexpr int kDepth = kMaxJoints;
  std::string text =
      "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n";
  text.reserve(static_cast<std::size_t>(kDepth) * 40);
  for (int i = 1; i < kDepth; ++i) text += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  for (int i = 0; i < kDepth; ++i) text += "}\n";
  text += "MOTION\nFrames: 1\nFrame Time: 1\n1 2 3\n";
  const Motion motion = read_bvh(text, "deep.bvh");
  ASSERT_EQ(motion.skeleton.joint_count(), kDepth);
  EXPECT_EQ(motion.skeleton.joints.back().parent, kDepth - 2);
  // 200,000 nested joints (a stack overflow for a recursive reader) are
  // refused at the joint past the limit.
  std::string deeper = text.substr(0, text.find("}\n"));
  for (int i = kDepth; i < 200000; ++i)
    deeper += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  try {
    read_bvh(deeper, "deeper.bvh");
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().line, 3 * kDepth + 3);  // JOINT J1024
    EXPECT_TRUE(error.message().starts_with("more than 1024 joints")) << error.message();
  }
}

TEST(BvhReader, ReportsEveryMalformedCaseWithItsLineAndColumn) {
  const auto cases = testing::malformed_cases();
  ASSERT_GE(cases.size(), 25u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      read_bvh(c.text, std::string(c.name) + ".bvh");
      ADD_FAILURE() << "no error";
    } catch (const InputError& error) {
      EXPECT_EQ(error.where().file, std::string(c.name) + ".bvh");
      EXPECT_EQ(error.where().line, c.line);
      EXPECT_EQ(error.where().column, c.column);
      EXPECT_EQ(error.message(), c.message);
      EXPECT_EQ(error.remedy_field(), c.remedy_field);
    }
  }
}

// What other readers load, we load, saying where the data may be off.
TEST(BvhReader, ReadsEveryVariantOtherReadersAcceptAndWarnsOnce) {
  const auto cases = testing::bvh_variant_cases();
  ASSERT_GE(cases.size(), 10u);
  const Motion valid = read_bvh(kValidBvh, "valid.bvh");
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    std::vector<std::string> warnings;
    BvhReadOptions options;
    if (c.fps > 0) options.fps = c.fps;
    const Motion motion = read_bvh(c.text, "variant.bvh", &warnings, options);
    EXPECT_EQ(motion.frame_count, c.frames);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], "variant.bvh:" + c.warning);
    EXPECT_EQ(motion.channel_values.size(),
              static_cast<std::size_t>(c.frames * motion.skeleton.channel_count));
    if (c.fps > 0) {
      EXPECT_DOUBLE_EQ(motion.frame_time, 1.0 / c.fps);
    }
    // No value is left out of range: bad ones take the frame before's.
    for (double value : motion.channel_values) EXPECT_TRUE(std::isfinite(value));
  }
}

TEST(BvhReader, KeepsTheDeclaredFramesOfALongerFile) {
  std::vector<std::string> warnings;
  const Motion motion = read_bvh(kValidBvh + "5 5 5 5 5 5 5 5 5\n", "longer.bvh", &warnings);
  ASSERT_EQ(motion.frame_count, 2);
  EXPECT_EQ(motion.frame(1)[0], 1.0);
  EXPECT_EQ(motion.frame(1)[7], 90.0);
}

TEST(BvhReader, AValueOutOfRangeTakesItsChannelsValueInTheFrameBefore) {
  std::vector<std::string> warnings;
  const Motion three = read_bvh(
      testing::valid_with("Frames: 2", "Frames: 3").substr(0, kValidBvh.find("0 0 0 0 0 0 0 0 0")) +
          "nan 0 0 0 0 0 0 30 0\n1 0 0 0 0 0 0 nan 0\n3 0 0 0 0 0 0 45 0\n",
      "held.bvh", &warnings);
  ASSERT_EQ(three.frame_count, 3);
  EXPECT_EQ(three.frame(0)[0], 1.0);   // before the first good value: that value
  EXPECT_EQ(three.frame(1)[7], 30.0);  // the frame before's
  EXPECT_EQ(three.frame(2)[7], 45.0);
}

TEST(BvhReader, ASkeletonOnlyFileHasNoFrames) {
  std::vector<std::string> warnings;
  const Motion motion = read_bvh(testing::kSkeletonOnlyBvh, "rest.bvh", &warnings);
  EXPECT_EQ(motion.frame_count, 0);
  EXPECT_EQ(motion.skeleton.joint_count(), 3);
  EXPECT_EQ(motion.frames_line, 17);
  EXPECT_TRUE(warnings.empty());
}

TEST(BvhReader, AFrameRateGivenReplacesTheFrameTime) {
  const Motion motion = read_bvh(kValidBvh, "valid.bvh", nullptr, BvhReadOptions{50.0});
  EXPECT_DOUBLE_EQ(motion.frame_time, 0.02);
}

TEST(BvhReader, ReportsAMissingFile) {
  try {
    read_bvh_file("/nonexistent/walk.bvh");
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "/nonexistent/walk.bvh: cannot open the motion file");
  }
}

// The reader's plain-decimal path and fast_float give every number the
// correctly rounded double, which strtod gives too: the frame values are
// strtod's, bit for bit, at the edges of the plain path (19 digits, 2^53,
// 22 decimals, signs, zeros) and beyond it (exponents, "1.", ".5").
TEST(BvhReader, ReadsEveryNumberAsStrtodDoes) {
  // (Values beyond 1e9 are out of range, replaced by the frame before's.)
  std::vector<std::string> numbers = {"0",
                                      "-0",
                                      "+0",
                                      "0.0",
                                      "-0.0",
                                      "007.5",
                                      "-12.345678",
                                      "+3.25",
                                      "1.",
                                      ".5",
                                      "-.5",
                                      "1e5",
                                      "-2.5E-3",
                                      "0.9007199254740992",  // 2^53 as digits
                                      "0.9007199254740993",  // 2^53 + 1
                                      "-900719925.4740993",
                                      "0.1234567890123456789",      // 19 digits
                                      "1.2345678901234567890",      // 20
                                      "0.0000000000000000000001",   // 22 decimals
                                      "0.00000000000000000000001",  // 23
                                      "123456.7890123456789",
                                      "999999999",
                                      "-999999999.999999"};
  std::mt19937_64 random(20131007);
  for (int i = 0; i < 2000; ++i) {
    const int integer_digits = static_cast<int>(random() % 9),
              fraction_digits = static_cast<int>(random() % 12);
    std::string number = random() % 2 ? "-" : "";
    number += std::to_string(random() % 10);
    for (int d = 0; d < integer_digits; ++d) number += static_cast<char>('0' + random() % 10);
    if (fraction_digits > 0) number += ".";
    for (int d = 0; d < fraction_digits; ++d) number += static_cast<char>('0' + random() % 10);
    numbers.push_back(number);
  }
  // One channel, one frame per number.
  std::string text =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 1 Xposition\n"
      " End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: " +
      std::to_string(numbers.size()) + "\nFrame Time: 0.01\n";
  for (const auto& number : numbers) text += number + "\n";
  const Motion motion = read_bvh(text, "numbers.bvh");
  ASSERT_EQ(motion.frame_count, static_cast<int>(numbers.size()));
  for (std::size_t i = 0; i < numbers.size(); ++i) {
    const double expected = std::strtod(numbers[i].c_str(), nullptr);
    const double read = motion.channel_values[i];
    EXPECT_TRUE(read == expected && std::signbit(read) == std::signbit(expected))
        << numbers[i] << ": " << read << " against strtod's " << expected;
  }
}

// A sample (what `info` reads) checks every line as the whole read does:
// the same errors, the same warnings, and the sampled frames' values.
void expect_sample_of(const std::string& text, const std::string& name, int count,
                      const BvhReadOptions& options = {}) {
  SCOPED_TRACE(name);
  std::vector<std::string> whole_warnings, sample_warnings;
  std::optional<Motion> whole;
  std::string whole_error, sample_error;
  try {
    whole = read_bvh(text, name, &whole_warnings, options);
  } catch (const InputError& error) {
    whole_error = error.what();
  }
  try {
    const BvhSample sample = read_bvh_sample(text, name, count, &sample_warnings, options);
    ASSERT_TRUE(whole) << "the sample read a file the whole read refuses: " << whole_error;
    EXPECT_EQ(sample.frame_count, whole->frame_count);
    EXPECT_EQ(sample.frames, sample_frames(whole->frame_count, count));
    ASSERT_EQ(sample.motion.frame_count, static_cast<int>(sample.frames.size()));
    EXPECT_EQ(sample.motion.frame_time, whole->frame_time);
    EXPECT_EQ(sample.motion.frames_line, whole->frames_line);
    EXPECT_EQ(sample.motion.skeleton.channel_count, whole->skeleton.channel_count);
    for (std::size_t i = 0; i < sample.frames.size(); ++i) {
      const auto expected = whole->frame(sample.frames[i]);
      const auto kept = sample.motion.frame(static_cast<int>(i));
      ASSERT_TRUE(std::equal(kept.begin(), kept.end(), expected.begin(), expected.end()))
          << "frame " << sample.frames[i];
    }
  } catch (const InputError& error) {
    sample_error = error.what();
  }
  EXPECT_EQ(sample_error, whole_error);
  EXPECT_EQ(sample_warnings, whole_warnings);
}

TEST(BvhReader, ASampleChecksEveryLineAsTheWholeReadDoes) {
  for (const auto& c : testing::malformed_cases()) expect_sample_of(c.text, c.name, 1);
  for (const auto& c : testing::bvh_variant_cases()) {
    BvhReadOptions options;
    if (c.fps > 0) options.fps = c.fps;
    for (const int count : {1, 2, 64}) expect_sample_of(c.text, c.name, count, options);
  }
  expect_sample_of(testing::kSkeletonOnlyBvh, "rest", 8);
}

TEST(BvhReader, ASampleOfARealCaptureHoldsItsFramesValues) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const auto files = testing::shared_bvh_files();
  ASSERT_FALSE(files.empty());
  for (std::size_t i = 0; i < files.size(); i += 7) {
    std::ifstream in(files[i], std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    expect_sample_of(text, files[i].string(), kAnalysisFrames);
    expect_sample_of(text, files[i].string(), 5);
  }
}

// Files of a few MiB and more are read another way (into huge pages, two
// halves at once from 16 MiB on: motion/input_file.h); what is read is the
// file's text all the same.
TEST(BvhReader, ALargeFileReadsAsItsText) {
  const fs::path dir = fs::temp_directory_path() / ("dyncomic-large-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const int frames : {300000, 1000000}) {  // about 6 and 20 MiB
    std::string text = valid_with("Frames: 2", "Frames: " + std::to_string(frames));
    text = text.substr(0, text.find("0 0 0 0 0 0 0 0 0"));
    for (int f = 0; f < frames; ++f)
      text += std::to_string(f) + " 0 -1.5 0 0 0 0 " + std::to_string(f % 360) + ".25 0\n";
    const fs::path path = dir / ("large-" + std::to_string(frames) + ".bvh");
    std::ofstream(path, std::ios::binary) << text;
    ASSERT_GE(fs::file_size(path), std::uintmax_t{4} << 20);
    const Motion from_file = read_bvh_file(path.string());
    const Motion from_text = read_bvh(text, path.string());
    ASSERT_EQ(from_file.frame_count, frames);
    EXPECT_TRUE(from_file.channel_values == from_text.channel_values);
    EXPECT_EQ(from_file.frame(frames - 1)[0], frames - 1);
    EXPECT_EQ(from_file.frame(frames / 2)[7], (frames / 2) % 360 + 0.25);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic
