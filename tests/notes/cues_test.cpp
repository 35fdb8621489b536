// WebVTT and SubRip cue files: the cues of valid files, the malformed
// corpus (malformed_cues.h), and which cues a panel's frames overlap.
#include "dyncomic/notes/cues.h"

#include <gtest/gtest.h>

#include "dyncomic/common/error.h"

#include "notes/malformed_cues.h"

namespace dyncomic {
namespace {

TEST(Cues, ReadsWebVttAndSubRipAlike) {
  const CueTrack vtt = parse_cues(testing::kValidVtt, CueFormat::kWebVtt, "take.vtt");
  const CueTrack srt = parse_cues(testing::kValidSrt, CueFormat::kSubRip, "take.srt");
  ASSERT_EQ(vtt.cues.size(), 3u);
  ASSERT_EQ(srt.cues.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(vtt.cues[k].start, srt.cues[k].start);
    EXPECT_DOUBLE_EQ(vtt.cues[k].end, srt.cues[k].end);
    EXPECT_EQ(vtt.cues[k].text, srt.cues[k].text);
  }
  EXPECT_EQ(vtt.cues[0].id, "intro");
  EXPECT_EQ(vtt.cues[0].line, 6);
  EXPECT_EQ(vtt.cues[0].text, "Walk in.");  // <v Director> markup removed
  EXPECT_EQ(vtt.cues[1].text, "Turn & look");
  EXPECT_DOUBLE_EQ(vtt.cues[1].start, 1.5);
  EXPECT_DOUBLE_EQ(vtt.cues[2].start, 3.5);  // MM:SS.mmm without hours
  EXPECT_EQ(srt.cues[2].id, "3");
}

TEST(Cues, MalformedCorpus) {
  for (const auto& c : testing::malformed_cue_cases()) {
    SCOPED_TRACE(c.name);
    const CueFormat format = c.vtt ? CueFormat::kWebVtt : CueFormat::kSubRip;
    if (c.line == 0) {
      const CueTrack track = parse_cues(c.text, format, "cues");
      std::string texts;
      for (const Cue& cue : track.cues) texts += (texts.empty() ? "" : "|") + cue.text;
      EXPECT_EQ(texts, c.message);
      continue;
    }
    try {
      parse_cues(c.text, format, "cues");
      ADD_FAILURE() << "read without error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, "cues");
      EXPECT_EQ(e.where().line, c.line);
      EXPECT_EQ(e.message(), c.message);
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
}

TEST(Cues, TextBetweenOverlappingCuesOnly) {
  const CueTrack track = parse_cues(testing::kValidVtt, CueFormat::kWebVtt, "take.vtt");
  EXPECT_EQ(cue_text_between(track, 0, 1), "Walk in.");
  EXPECT_EQ(cue_text_between(track, 1, 1.5), "");  // touching ends only
  EXPECT_EQ(cue_text_between(track, 0.5, 2), "Walk in. / Turn & look");
  EXPECT_EQ(cue_text_between(track, 3, 4), "Turn & look / Stop.");
  EXPECT_EQ(cue_text_between(track, 4, 9), "");
  EXPECT_EQ(cue_boundaries(track), (std::vector<double>{0, 1, 1.5, 3.5, 4}));
}

}  // namespace
}  // namespace dyncomic
