// Storyboard production as a user runs it: page boxes a print shop reads
// (pdfinfo -box, qpdf --check), crop marks, notes from WebVTT and SubRip
// cue files under the panels they overlap, timecode, manga reading order
// and a choice of panels.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "notes/malformed_cues.h"
#include "support/pdf_inspect.h"
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_folder_test.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::run_dyncomic;

// A PDF page's boxes as pdfinfo -box prints them: [x0, y0, x1, y1], points.
using Box = std::array<double, 4>;
struct PageBoxes {
  Box media, crop, bleed, trim, art;
};

class StoryboardCli : public testing::TempFolderTest {
 protected:
  // Every page's boxes, by pdfinfo -box.
  static std::vector<PageBoxes> boxes_of(const std::string& pdf) {
    const auto info = testing::run_tool("pdfinfo -box -f 1 -l 9999 '" + pdf + "'");
    EXPECT_EQ(info.exit_code, 0) << info.output;
    std::map<int, PageBoxes> pages;
    const std::regex line(R"(Page +(\d+) +(\w+)Box: +([-\d.]+) +([-\d.]+) +([-\d.]+) +([-\d.]+))");
    std::istringstream in(info.output);
    for (std::string text; std::getline(in, text);) {
      std::smatch m;
      if (!std::regex_search(text, m, line)) continue;
      const Box box{std::stod(m[3]), std::stod(m[4]), std::stod(m[5]), std::stod(m[6])};
      PageBoxes& page = pages[std::stoi(m[1])];
      const std::string kind = m[2];
      (kind == "Media"   ? page.media
       : kind == "Crop"  ? page.crop
       : kind == "Bleed" ? page.bleed
       : kind == "Trim"  ? page.trim
                         : page.art) = box;
    }
    std::vector<PageBoxes> result;
    for (const auto& [number, page] : pages) result.push_back(page);
    return result;
  }
  static void expect_box(const Box& box, const Box& expected, const char* what) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(box[k], expected[k], 0.01) << what << " [" << k << "]";
  }
  static void expect_qpdf_clean(const std::string& pdf) {
    const auto check = testing::run_tool("qpdf --check '" + pdf + "'");
    EXPECT_EQ(check.exit_code, 0) << check.output;
    EXPECT_NE(check.output.find("No syntax or stream encoding errors"), std::string::npos)
        << check.output;
  }
};

const std::string kExample = testing::example_motion().string();
constexpr double kComicBookTrimWidth = 6.625 * 72, kComicBookTrimHeight = 10.25 * 72;
constexpr double kComicBookBleed = 0.125 * 72;

TEST_F(StoryboardCli, ComicBookPagesCarryTrimAndBleedBoxes) {
  if (!testing::expect_tool("pdfinfo") || !testing::expect_tool("qpdf")) return;
  for (const char* name : {"a.pdf", "b.pdf"}) {
    const auto result = run_dyncomic({"comic", kExample, "--layout", "comic-book", "--panels", "9",
                                      "-o", path(name), "--plan", path("plan.json")});
    ASSERT_EQ(result.exit_code, 0) << result.err;
  }
  EXPECT_EQ(read(path("a.pdf")), read(path("b.pdf")));  // two runs, the same bytes
  const json plan = json::parse(read(path("plan.json")));
  const double width = plan["page"]["width"], height = plan["page"]["height"];
  EXPECT_NEAR(width, kComicBookTrimWidth, 0.01);
  EXPECT_NEAR(height, kComicBookTrimHeight, 0.01);
  const auto pages = boxes_of(path("a.pdf"));
  ASSERT_EQ(pages.size(), plan["pages"].size());
  const double b = kComicBookBleed;
  for (const PageBoxes& page : pages) {
    expect_box(page.trim, {b, b, b + width, b + height}, "TrimBox");
    expect_box(page.bleed, {0, 0, width + 2 * b, height + 2 * b}, "BleedBox");
    expect_box(page.media, page.bleed, "MediaBox");
  }
  expect_qpdf_clean(path("a.pdf"));
  // The metadata survives the rewriting.
  const testing::PdfInfo info = testing::read_pdf(read(path("a.pdf")));
  EXPECT_FALSE(info.title.empty());
  EXPECT_NE(info.creator.find("dyncomic"), std::string::npos);
  EXPECT_FALSE(info.outline.empty());
}

TEST_F(StoryboardCli, LayoutsWithoutBleedHaveAllBoxesEqual) {
  if (!testing::expect_tool("pdfinfo") || !testing::expect_tool("qpdf")) return;
  for (const char* layout : {"a4-storyboard", "letter-landscape", "figure-strip", "manga"}) {
    SCOPED_TRACE(layout);
    ASSERT_EQ(run_dyncomic({"comic", kExample, "--layout", layout, "-o", path("c.pdf")}).exit_code,
              0);
    for (const PageBoxes& page : boxes_of(path("c.pdf"))) {
      expect_box(page.trim, page.media, "TrimBox");
      expect_box(page.bleed, page.media, "BleedBox");
      expect_box(page.crop, page.media, "CropBox");
    }
    expect_qpdf_clean(path("c.pdf"));
  }
}

TEST_F(StoryboardCli, CropMarksLieOutsideTheBleedBox) {
  if (!testing::expect_tool("pdfinfo") || !testing::expect_tool("qpdf")) return;
  std::string layout = read(DYNCOMIC_SOURCE_DIR "/layouts/comic-book.xml");
  const std::string page = "<page size=\"Comic\" bleed=\"0.125in\"/>";
  ASSERT_NE(layout.find(page), std::string::npos);
  layout.replace(layout.find(page), page.size(),
                 "<page size=\"Comic\" bleed=\"0.125in\" crop-marks=\"true\"/>");
  const std::string file = write("marked.xml", layout);
  const auto result =
      run_dyncomic({"comic", kExample, "--layout", file, "--panels", "4", "-o", path("m.pdf")});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto pages = boxes_of(path("m.pdf"));
  ASSERT_FALSE(pages.empty());
  // The media box is the bleed box and the marks' room (24 pt) on every side.
  constexpr double kRoom = 24;
  const double b = kComicBookBleed, w = kComicBookTrimWidth, h = kComicBookTrimHeight;
  for (const PageBoxes& p : pages) {
    expect_box(p.media, {0, 0, w + 2 * (b + kRoom), h + 2 * (b + kRoom)}, "MediaBox");
    expect_box(p.bleed, {kRoom, kRoom, kRoom + w + 2 * b, kRoom + h + 2 * b}, "BleedBox");
    expect_box(p.trim, {kRoom + b, kRoom + b, kRoom + b + w, kRoom + b + h}, "TrimBox");
  }
  expect_qpdf_clean(path("m.pdf"));
  // Ink of the marks in the room outside the bleed box, on the trim lines'
  // extensions (PDF y up, raster y down: symmetric here), and none in the
  // room's corners, where no trim line runs.
  const std::string pdf = read(path("m.pdf"));
  const double x = kRoom + b;  // the left trim line
  EXPECT_GT(testing::ink_fraction(pdf, 0, Rect{x - 1, 2, 2, kRoom - 4}, 0xFFFFFF, 288), 0.05);
  EXPECT_GT(testing::ink_fraction(pdf, 0, Rect{2, x - 1, kRoom - 4, 2}, 0xFFFFFF, 288), 0.05);
  EXPECT_EQ(testing::ink_fraction(pdf, 0, Rect{0, 0, kRoom - 6, kRoom - 6}, 0xFFFFFF, 288), 0);
}

// Three cues over the plan's panels: one inside panel 1, one from the middle
// of panel 2 to the middle of panel 3, one inside the last panel.
struct CueCase {
  std::string vtt, srt;
  std::vector<std::vector<int>> panels_of_cue;  // 0-based panels each cue overlaps
};

std::string vtt_time(double t) {
  char text[32];
  const int ms = static_cast<int>(std::lround(t * 1000));
  std::snprintf(text, sizeof text, "%02d:%02d:%02d.%03d", ms / 3600000, ms / 60000 % 60,
                ms / 1000 % 60, ms % 1000);
  return text;
}

CueCase three_cues(const json& plan, double frame_time) {
  std::vector<std::pair<double, double>> times;  // each panel's [start, end) seconds
  for (const auto& page : plan["pages"])
    for (const auto& row : page["rows"])
      for (const auto& panel : row["panels"])
        times.emplace_back(panel["first"].get<int>() * frame_time,
                           (panel["last"].get<int>() + 1) * frame_time);
  const auto mid = [&](std::size_t k) { return (times[k].first + times[k].second) / 2; };
  const auto inner = [&](std::size_t k, double f) {
    return times[k].first + f * (times[k].second - times[k].first);
  };
  const std::size_t last = times.size() - 1;
  const std::pair<double, double> cues[] = {
      {inner(0, 0.25), inner(0, 0.75)}, {mid(1), mid(2)}, {inner(last, 0.25), inner(last, 0.75)}};
  const char* texts[] = {"Alpha enters", "Bravo turns", "Charlie stops"};
  CueCase c;
  c.vtt = "WEBVTT\n\n";
  for (int k = 0; k < 3; ++k) {
    const std::string from = vtt_time(cues[k].first), to = vtt_time(cues[k].second);
    c.vtt += "cue" + std::to_string(k + 1) + "\n" + from + " --> " + to + "\n" + texts[k] + "\n\n";
    std::string srt_from = from, srt_to = to;
    srt_from[8] = srt_to[8] = ',';
    c.srt += std::to_string(k + 1) + "\r\n" + srt_from + " --> " + srt_to + "\r\n" + texts[k] +
             "\r\n\r\n";
  }
  c.panels_of_cue = {{0}, {1, 2}, {static_cast<int>(last)}};
  return c;
}

TEST_F(StoryboardCli, NotesShowUnderThePanelsTheirCuesOverlapAndNowhereElse) {
  if (!testing::expect_tool("pdftotext")) return;
  ASSERT_EQ(
      run_dyncomic({"comic", kExample, "--panels", "5", "--plan", path("plan.json")}).exit_code, 0);
  const json plan = json::parse(read(path("plan.json")));
  const auto info = run_dyncomic({"info", kExample, "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const double frame_time = json::parse(info.out)["frame_time"];
  const CueCase cues = three_cues(plan, frame_time);
  const std::string vtt = write("notes.vtt", cues.vtt), srt = write("notes.srt", cues.srt);
  for (const auto& [notes, out] : {std::pair{vtt, path("v.pdf")}, std::pair{srt, path("s.pdf")}}) {
    const auto result = run_dyncomic({"comic", kExample, "--panels", "5", "--notes", notes, "-o",
                                      out, "--plan", path("with-notes.json")});
    ASSERT_EQ(result.exit_code, 0) << result.err;
    // Notes change no panel.
    EXPECT_EQ(json::parse(read(path("with-notes.json"))), plan);
  }
  // The SRT form of the same cues gives the same PDF.
  EXPECT_EQ(read(path("v.pdf")), read(path("s.pdf")));
  const char* words[] = {"Alpha", "Bravo", "Charlie"};
  int panel = 0;
  std::map<int, std::string> caption_text;  // panel → text in its caption band
  std::string all_text;
  for (std::size_t p = 0; p < plan["pages"].size(); ++p) {
    const std::string page = std::to_string(p + 1);
    all_text +=
        testing::run_tool("pdftotext -f " + page + " -l " + page + " '" + path("v.pdf") + "' -")
            .output;
    for (const auto& row : plan["pages"][p]["rows"]) {
      for (const auto& placed : row["panels"]) {
        // The caption band under the panel: pdftotext's crop at 72 dpi is in points.
        const double x = placed["x"], w = placed["w"];
        const double y = placed["y"].get<double>() + placed["h"].get<double>();
        // The plan names no caption height: the a4-storyboard layout's 7.5 mm.
        const double h = plan["page"].value("caption_height", 7.5 * 72 / 25.4);
        char crop[160];
        std::snprintf(crop, sizeof crop, "-x %d -y %d -W %d -H %d", static_cast<int>(x),
                      static_cast<int>(y), static_cast<int>(std::ceil(w)),
                      static_cast<int>(std::ceil(h)));
        caption_text[panel++] =
            testing::squeeze(testing::run_tool("pdftotext -f " + page + " -l " + page + " " + crop +
                                               " '" + path("v.pdf") + "' -")
                                 .output);
      }
    }
  }
  ASSERT_EQ(panel, 5);
  for (int k = 0; k < 3; ++k) {
    int shown = 0;
    for (int n = 0; n < panel; ++n) {
      const bool overlaps = std::find(cues.panels_of_cue[k].begin(), cues.panels_of_cue[k].end(),
                                      n) != cues.panels_of_cue[k].end();
      EXPECT_EQ(caption_text[n].find(words[k]) != std::string::npos, overlaps)
          << words[k] << " under panel " << n + 1 << ": " << caption_text[n];
    }
    for (std::size_t at = all_text.find(words[k]); at != std::string::npos;
         at = all_text.find(words[k], at + 1))
      ++shown;
    EXPECT_EQ(shown, static_cast<int>(cues.panels_of_cue[k].size())) << words[k];
  }
}

TEST_F(StoryboardCli, ALongNoteIsShortenedAndKeptWholeAsAnAnnotation) {
  if (!testing::expect_tool("qpdf")) return;
  std::string text;
  for (int k = 0; k < 500; ++k) text += "word" + std::to_string(k) + " ";
  const std::string notes = write("long.vtt", "WEBVTT\n\n00:00.000 --> 00:01.000\n" + text + "\n");
  const auto result =
      run_dyncomic({"comic", kExample, "--panels", "3", "--notes", notes, "-o", path("l.pdf")});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  expect_qpdf_clean(path("l.pdf"));
  const auto qdf =
      testing::run_tool("qpdf --qdf --object-streams=disable '" + path("l.pdf") + "' -");
  EXPECT_NE(qdf.output.find("/Subtype /Text"), std::string::npos);
  EXPECT_NE(qdf.output.find("word499"), std::string::npos);  // the whole text
  const testing::PdfInfo info = testing::read_pdf(read(path("l.pdf")));
  EXPECT_NE(info.pages[0].text.find("word0"), std::string::npos);
  EXPECT_EQ(info.pages[0].text.find("word499"), std::string::npos);       // shortened on the page
  EXPECT_NE(info.pages[0].text.find("\xE2\x80\xA6"), std::string::npos);  // with an ellipsis
}

TEST_F(StoryboardCli, MalformedCueFilesGetLocatedOneLineErrors) {
  for (const auto& c : testing::malformed_cue_cases()) {
    SCOPED_TRACE(c.name);
    const std::string file = write(c.vtt ? "cues.vtt" : "cues.srt", c.text);
    const auto result =
        run_dyncomic({"comic", kExample, "--panels", "2", "--notes", file, "-o", path("n.pdf")});
    if (c.line == 0) {
      EXPECT_EQ(result.exit_code, 0) << result.err;
      continue;
    }
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_EQ(result.err, file + ":" + std::to_string(c.line) + ": " + c.message + "\n");
    EXPECT_FALSE(fs::exists(path("n.pdf")));
  }
}

TEST_F(StoryboardCli, CaptionsNumberPanelsAndShowTimecode) {
  ASSERT_EQ(run_dyncomic({"comic", kExample, "--panels", "4", "-o", path("t.pdf"), "--timecode-fps",
                          "25", "--timecode-start", "01:00:00:00"})
                .exit_code,
            0);
  const std::string text = testing::read_pdf(read(path("t.pdf"))).pages[0].text;
  for (const char* shown : {"#1", "#2", "#3", "#4", "01:00:00:00"})
    EXPECT_NE(text.find(shown), std::string::npos) << shown << " in " << text;
  const auto bad_rate =
      run_dyncomic({"comic", kExample, "-o", path("x.pdf"), "--timecode-fps", "31"});
  EXPECT_EQ(bad_rate.exit_code, 2);
  EXPECT_TRUE(bad_rate.err.starts_with("dyncomic: --timecode-fps 31: expected a timecode rate"))
      << bad_rate.err;
  const auto bad_start =
      run_dyncomic({"comic", kExample, "-o", path("x.pdf"), "--timecode-start", "1:00"});
  EXPECT_EQ(bad_start.exit_code, 2);
  EXPECT_TRUE(bad_start.err.starts_with("dyncomic: --timecode-start 1:00: ")) << bad_start.err;
  const auto dropped = run_dyncomic({"comic", kExample, "-o", path("x.pdf"), "--timecode-fps",
                                     "29.97", "--timecode-start", "00:01:00;00"});
  EXPECT_EQ(dropped.exit_code, 2);
  EXPECT_NE(dropped.err.find("drop-frame"), std::string::npos) << dropped.err;
}

TEST_F(StoryboardCli, PanelsOnlyPrintsTheChosenPanelsWithTheirNumbers) {
  const auto result = run_dyncomic({"comic", kExample, "--panels", "6", "--panels-only", "2,4-5",
                                    "-o", path("p.pdf"), "--plan", path("p.json")});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json plan = json::parse(read(path("p.json")));
  const json all =
      json::parse(run_dyncomic({"comic", kExample, "--panels", "6", "--plan", "-"}).out);
  std::vector<int> firsts, all_firsts;
  for (const auto& page : plan["pages"])
    for (const auto& row : page["rows"])
      for (const auto& panel : row["panels"]) firsts.push_back(panel["first"]);
  for (const auto& page : all["pages"])
    for (const auto& row : page["rows"])
      for (const auto& panel : row["panels"]) all_firsts.push_back(panel["first"]);
  ASSERT_EQ(all_firsts.size(), 6u);
  EXPECT_EQ(firsts, (std::vector<int>{all_firsts[1], all_firsts[3], all_firsts[4]}));
  const std::string text = testing::read_pdf(read(path("p.pdf"))).pages[0].text;
  for (const char* shown : {"#2", "#4", "#5"}) EXPECT_NE(text.find(shown), std::string::npos);
  for (const char* gone : {"#1", "#3", "#6"}) EXPECT_EQ(text.find(gone), std::string::npos);
  const auto too_far =
      run_dyncomic({"comic", kExample, "--panels", "6", "--panels-only", "7", "--plan", "-"});
  EXPECT_EQ(too_far.exit_code, 2);
  EXPECT_EQ(too_far.err, "dyncomic: --panels-only 7: the comic has 6 panels, numbered 1 to 6\n");
  const auto bad = run_dyncomic({"comic", kExample, "--panels-only", "3-", "--plan", "-"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--panels-only 3-: expected panel numbers"), std::string::npos) << bad.err;
  const auto fit = run_dyncomic({"comic", kExample, "--fit", "--panels-only", "1", "--plan", "-"});
  EXPECT_EQ(fit.exit_code, 2);
  EXPECT_NE(fit.err.find("--panels-only"), std::string::npos) << fit.err;
}

TEST_F(StoryboardCli, MangaPanelsReadRightToLeftOnEveryRow) {
  const auto result =
      run_dyncomic({"comic", kExample, "--layout", "manga", "--panels", "12", "--plan", "-"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json plan = json::parse(result.out);
  int rows_of_several = 0;
  for (const auto& page : plan["pages"]) {
    for (const auto& row : page["rows"]) {
      const auto& panels = row["panels"];
      if (panels.size() > 1) ++rows_of_several;
      // The first panel at the right margin, each next one left of it.
      const double right =
          plan["page"]["width"].get<double>() - plan["page"]["margins"][1].get<double>();
      EXPECT_NEAR(panels[0]["x"].get<double>() + panels[0]["w"].get<double>(), right, 0.5);
      for (std::size_t k = 1; k < panels.size(); ++k)
        EXPECT_LT(panels[k]["x"].get<double>(), panels[k - 1]["x"].get<double>());
    }
  }
  EXPECT_GE(rows_of_several, 2);
}

TEST_F(StoryboardCli, NotesCutSplitsPanelsAtCueBoundaries) {
  ASSERT_EQ(
      run_dyncomic({"comic", kExample, "--panels", "2", "--plan", path("two.json")}).exit_code, 0);
  const json two = json::parse(read(path("two.json")));
  const auto info = run_dyncomic({"info", kExample, "--json"});
  const double frame_time = json::parse(info.out)["frame_time"];
  // A cue from a third into the first panel: the comic gains a cut near there.
  const int first_last = two["pages"][0]["rows"][0]["panels"][0]["last"];
  const double at = first_last * frame_time / 3;
  const std::string notes = write("cut.vtt", "WEBVTT\n\n" + vtt_time(at) + " --> " +
                                                 vtt_time(first_last * frame_time) + "\nHere\n");
  const auto cut = run_dyncomic(
      {"comic", kExample, "--panels", "2", "--notes", notes, "--notes-cut", "--plan", "-"});
  ASSERT_EQ(cut.exit_code, 0) << cut.err;
  std::vector<int> firsts;
  const json refined = json::parse(cut.out);
  for (const auto& page : refined["pages"])
    for (const auto& row : page["rows"])
      for (const auto& panel : row["panels"]) firsts.push_back(panel["first"]);
  EXPECT_GT(firsts.size(), 2u);
  bool near = false;
  for (const int f : firsts) near = near || std::abs(f * frame_time - at) <= 0.5 + frame_time;
  EXPECT_TRUE(near) << "no panel starts within 0.5 s of " << at << " s";
  // The notes file is an input: -o never overwrites it.
  const auto over =
      run_dyncomic({"comic", kExample, "--notes", notes, "-o", notes, "--format", "pdf"});
  EXPECT_EQ(over.exit_code, 2) << over.err;
  EXPECT_NE(over.err.find("that is the input"), std::string::npos) << over.err;
  EXPECT_TRUE(read(notes).starts_with("WEBVTT"));
  const auto alone = run_dyncomic({"comic", kExample, "--notes-cut", "--plan", "-"});
  EXPECT_EQ(alone.exit_code, 2);
  EXPECT_NE(alone.err.find("--notes-cut"), std::string::npos) << alone.err;
}

}  // namespace
}  // namespace dyncomic
