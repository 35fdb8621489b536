// `dyncomic demo` and `dyncomic timebar` run as a user runs them.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dyncomic/layout/resources.h"

#include "support/pdf_inspect.h"
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_folder_test.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;
using testing::run_dyncomic;

class RenderCli : public testing::TempFolderTest {};

TEST_F(RenderCli, DemoWritesAComic) {
  const auto result = run_dyncomic({"demo", "-o", path("demo.pdf")});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("walk_and_wave.bvh"), std::string::npos) << result.err;
  const testing::PdfInfo info = testing::read_pdf(read(path("demo.pdf")));
  ASSERT_GE(info.pages.size(), 1u);
  EXPECT_EQ(info.title, "dyncomic demo: walk and wave");
  EXPECT_NE(info.pages[0].text.find("frames 0"), std::string::npos);
  EXPECT_FALSE(info.outline.empty());
}

// Two runs, two processes: the same bytes (the date is the example's, not now).
TEST_F(RenderCli, DemoIsByteIdentical) {
  for (const char* name : {"a.pdf", "b.pdf", "a.svg", "b.svg"})
    ASSERT_EQ(run_dyncomic({"demo", "-o", path(name), "--layout", "figure-strip"}).exit_code, 0);
  EXPECT_EQ(read(path("a.pdf")), read(path("b.pdf")));
  EXPECT_EQ(read(path("a.svg")), read(path("b.svg")));
}

// The document date: $SOURCE_DATE_EPOCH when set, else the motion file's
// modification time (the command line resolves both; the library reads no
// environment).
TEST_F(RenderCli, SourceDateEpochDatesTheDocument) {
  ::setenv("SOURCE_DATE_EPOCH", "1600000000", 1);
  ASSERT_EQ(run_dyncomic({"demo", "-o", path("dated.pdf")}).exit_code, 0);
  ::unsetenv("SOURCE_DATE_EPOCH");
  EXPECT_EQ(testing::read_pdf(read(path("dated.pdf"))).creation_date, 1600000000);
  ASSERT_EQ(run_dyncomic({"demo", "-o", path("undated.pdf")}).exit_code, 0);
  const auto modified = fs::last_write_time(testing::example_motion());
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(
      std::chrono::file_clock::to_sys(modified).time_since_epoch());
  EXPECT_EQ(testing::read_pdf(read(path("undated.pdf"))).creation_date, seconds.count());
}

// $DYNCOMIC_DATA_DIR is searched first: a studio's own layouts by name.
TEST_F(RenderCli, DataDirFromTheEnvironment) {
  fs::create_directories(path("data") + "/layouts");
  std::ofstream(path("data") + "/layouts/studio.xml")
      << R"(<layout name="studio"><page size="A5"/></layout>)";
  ::setenv("DYNCOMIC_DATA_DIR", path("data").c_str(), 1);
  const auto studio = run_dyncomic({"demo", "-o", path("studio.pdf"), "--layout", "studio"});
  ::unsetenv("DYNCOMIC_DATA_DIR");
  ASSERT_EQ(studio.exit_code, 0) << studio.err;
  EXPECT_NEAR(testing::read_pdf(read(path("studio.pdf"))).pages.at(0).width, 419.53, 0.01);
  EXPECT_EQ(run_dyncomic({"demo", "-o", path("none.pdf"), "--layout", "studio"}).exit_code, 1);
}

TEST_F(RenderCli, DemoToStandardOutputAndPng) {
  const auto pdf = run_dyncomic({"demo", "-o", "-"});
  ASSERT_EQ(pdf.exit_code, 0) << pdf.err;
  EXPECT_TRUE(pdf.out.starts_with("%PDF-"));
  const auto png = run_dyncomic({"demo", "-o", "-", "--format", "png", "--dpi", "30"});
  ASSERT_EQ(png.exit_code, 0) << png.err;
  ASSERT_GT(png.out.size(), 24u);
  EXPECT_EQ(png.out.substr(1, 3), "PNG");
  // A4 at 30 dpi: 248 × 351 pixels per page.
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png.out[at]) << 24) |
           (static_cast<unsigned char>(png.out[at + 1]) << 16) |
           (static_cast<unsigned char>(png.out[at + 2]) << 8) |
           static_cast<unsigned char>(png.out[at + 3]);
  };
  EXPECT_EQ(be32(16), 248);
  EXPECT_EQ(be32(20) % 351, 0);
}

TEST_F(RenderCli, JapaneseTitle) {
  const std::string title =
      "\xE6\xAD\xA9\xE3\x81\x84\xE3\x81\xA6\xE6\x89\x8B\xE3\x82\x92\xE6\x8C\xAF\xE3\x82\x8B";
  ASSERT_EQ(run_dyncomic({"demo", "-o", path("ja.pdf"), "--title", title}).exit_code, 0);
  const testing::PdfInfo info = testing::read_pdf(read(path("ja.pdf")));
  EXPECT_EQ(info.title, title);
  ASSERT_FALSE(info.pages.empty());
  EXPECT_NE(info.pages[0].text.find(title), std::string::npos);
}

// A malformed layout or template: exit 1, "file:line:col: message", and no
// output file — an existing one stays as it was.
TEST_F(RenderCli, MalformedLayoutOrTemplate) {
  const std::string layout =
      write("bad-layout.xml", "<layout>\n  <page size=\"A4\" colour=\"red\"/>\n</layout>\n");
  const std::string look =
      write("bad-template.xml", "<template>\n<figure width=\"thick\"/>\n</template>\n");
  const auto bad_layout = run_dyncomic({"demo", "-o", path("x.pdf"), "--layout", layout});
  EXPECT_EQ(bad_layout.exit_code, 1);
  EXPECT_TRUE(bad_layout.err.starts_with(layout + ":2:19: unknown attribute 'colour' on <page>"))
      << bad_layout.err;
  EXPECT_FALSE(fs::exists(path("x.pdf")));

  const std::string existing = write("keep.pdf", "old bytes");
  const auto bad_template = run_dyncomic({"demo", "-o", existing, "--template", look});
  EXPECT_EQ(bad_template.exit_code, 1);
  EXPECT_TRUE(bad_template.err.starts_with(look + ":2:9: 'thick' is no length"))
      << bad_template.err;
  EXPECT_EQ(read(existing), "old bytes");
  // Nothing else was left behind (no temporary file).
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 3);

  const auto missing = run_dyncomic({"demo", "-o", path("y.pdf"), "--template", "no-such-look"});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("no such template"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(path("y.pdf")));
}

TEST_F(RenderCli, BadUsage) {
  EXPECT_EQ(run_dyncomic({"demo", "-o", path("x.jpeg")}).exit_code, 2);
  EXPECT_EQ(run_dyncomic({"demo", "-o", path("x.pdf"), "--format", "tiff"}).exit_code, 2);
  EXPECT_EQ(run_dyncomic({"demo", "-o", path("x.png"), "--dpi", "0"}).exit_code, 2);
  EXPECT_EQ(run_dyncomic({"demo"}).exit_code, 2);
  EXPECT_FALSE(fs::exists(path("x.pdf")));
}

// The library names the parameter, the command line its option and what
// was typed: every one of these is bad usage (exit 2), never bad input.
TEST_F(RenderCli, RequestErrorsNameTheOption) {
  const std::string example = testing::example_motion().string();
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"timebar", example, "-o", path("t.svg"), "--height", "5mm"},
       "dyncomic: --height 5mm: panels need 24 pt (8.5 mm) at least\n"},
      {{"timebar", example, "-o", path("t.svg"), "--width", "10mm"},
       "dyncomic: --width 10mm: too narrow for a time bar of panels 70.8661 pt high\n"},
      {{"demo", "-o", path("t.png"), "--dpi", "5"},
       "dyncomic: --dpi 5: expected 10 to 2400 pixels per inch\n"},
      // Too large a PNG is a --dpi problem, known only once the pages are.
      {{"comic", example, "-o", path("t.png"), "--dpi", "2400", "--panels", "20"},
       "dyncomic: --dpi 2400: a PNG of 19843 × 28063 pixels (1 page) is too large; lower the "
       "resolution, show fewer frames, or write PDF\n"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args[0] + " " + c.args[c.args.size() - 1]);
    const auto result = run_dyncomic(c.args);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_EQ(result.err, c.message);
    EXPECT_FALSE(fs::exists(path("t.svg")) || fs::exists(path("t.png")));
  }
  // A title no font can draw: the --title option, not a file.
  const auto title = run_dyncomic({"demo", "-o", path("t.pdf"), "--title", "\xF3\xB0\x80\x80"});
  EXPECT_EQ(title.exit_code, 2);
  EXPECT_TRUE(title.err.starts_with("dyncomic: --title: no installed font has a glyph for U+F0000"))
      << title.err;
}

TEST_F(RenderCli, TimebarOnRealData) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const std::string motion = (testing::shared_data_dir() / "cmu-131" / "131_03.bvh").string();
  const auto result = run_dyncomic({"timebar", motion, "-o", path("bar.pdf"), "--width", "180mm"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const testing::PdfInfo info = testing::read_pdf(read(path("bar.pdf")));
  ASSERT_EQ(info.pages.size(), 1u);
  EXPECT_NEAR(info.pages[0].width, 180 * 72 / 25.4, 0.01);
  // Time labels under the axis, ending in seconds.
  EXPECT_TRUE(std::regex_search(info.pages[0].text, std::regex("[0-9] ?s"))) << info.pages[0].text;
  const auto svg = run_dyncomic(
      {"timebar", motion, "-o", path("bar.svg"), "--width", "120mm", "--template", "paper"});
  ASSERT_EQ(svg.exit_code, 0) << svg.err;
  EXPECT_NE(read(path("bar.svg")).find("width=\"340.157"), std::string::npos);
}

// A bad motion: exit 1, the file and line of the problem, no output.
TEST_F(RenderCli, TimebarBadMotion) {
  const std::string motion =
      write("broken.bvh",
            "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n"
            "}\nMOTION\nFrames: 2\nFrame Time: 0.0333\n0 0 0\n0 0\n");
  const auto result = run_dyncomic({"timebar", motion, "-o", path("bar.pdf")});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(std::regex_search(
      result.err,
      std::regex("^" + std::regex_replace(motion, std::regex("[.]"), "[.]") + ":[0-9]+")))
      << result.err;
  EXPECT_FALSE(fs::exists(path("bar.pdf")));
  EXPECT_EQ(run_dyncomic({"timebar", motion, "-o", path("bar.pdf"), "--width", "12qq"}).exit_code,
            2);
  EXPECT_EQ(run_dyncomic({"timebar", motion, "-o", path("bar.pdf"), "--width", "5mm"}).exit_code,
            2);
}

// `dyncomic comic -o`: the pages drawn are the pages planned. The plan
// (--plan, same run) gives every panel's rectangle; the PDF must have the
// plan's pages at the layout's size, each panel's caption as text, and ink
// inside each panel's rectangle. A layout with a bleed prints `bleed` points
// beyond the trim page on every side.
void expect_pdf_follows_plan(const std::string& pdf, const nlohmann::json& plan, double bleed = 0) {
  const testing::PdfInfo info = testing::read_pdf(pdf);
  ASSERT_EQ(info.pages.size(), plan["pages"].size());
  const testing::PdfRaster raster(pdf, 36);
  for (std::size_t p = 0; p < info.pages.size(); ++p) {
    EXPECT_NEAR(info.pages[p].width, plan["page"]["width"].get<double>() + 2 * bleed, 0.01);
    EXPECT_NEAR(info.pages[p].height, plan["page"]["height"].get<double>() + 2 * bleed, 0.01);
    for (const auto& row : plan["pages"][p]["rows"]) {
      for (const auto& panel : row["panels"]) {
        // Every shipped layout's caption shows the frame range "first–last".
        const std::string caption = std::to_string(panel["first"].get<int>()) + "\xE2\x80\x93" +
                                    std::to_string(panel["last"].get<int>());
        EXPECT_NE(info.pages[p].text.find(caption), std::string::npos) << caption;
        const Rect inner{panel["x"].get<double>() + bleed + 5, panel["y"].get<double>() + bleed + 5,
                         panel["w"].get<double>() - 10, panel["h"].get<double>() - 10};
        EXPECT_GT(raster.ink(static_cast<int>(p), inner, 0xFFFFFF), 0.005) << caption;
      }
    }
  }
}

TEST_F(RenderCli, ComicDrawsThePagesItPlans) {
  const std::string example = testing::example_motion().string();
  const auto result = run_dyncomic({"comic", example, "-o", path("walk.pdf"), "--plan",
                                    path("walk.json"), "--panels", "12", "--template", "paper"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "wrote " + path("walk.pdf") + ": 1 page, 12 panels (panels)\n");
  const auto plan = nlohmann::json::parse(read(path("walk.json")));
  EXPECT_NEAR(plan["page"]["width"].get<double>(), 595.276, 0.01);  // a4-storyboard
  expect_pdf_follows_plan(read(path("walk.pdf")), plan);
  if (testing::expect_tool("qpdf")) {
    EXPECT_EQ(testing::run_tool("qpdf --check '" + path("walk.pdf") + "'").exit_code, 0);
    for (const testing::PdfFont& font : testing::pdf_fonts(path("walk.pdf"))) {
      EXPECT_TRUE(font.embedded) << font.name;
      EXPECT_EQ(font.type.find("Type 3"), std::string::npos) << font.name;
    }
  }
}

TEST_F(RenderCli, ComicOnRealDataInEveryLayout) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const std::string motion = (testing::shared_data_dir() / "cmu-131" / "131_03.bvh").string();
  for (const char* layout : {"a4-storyboard", "letter-landscape", "figure-strip", "comic-book"}) {
    SCOPED_TRACE(layout);
    const auto result =
        run_dyncomic({"comic", motion, "--layout", layout, "--fit", "-o", path("c.pdf"), "--plan",
                      path("c.json"), "--template", "blueprint"});
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const auto plan = nlohmann::json::parse(read(path("c.json")));
    const double bleed =
        load_layout(layout, testing::project_data_dirs()).bleed;  // comic-book: 1/8 in
    expect_pdf_follows_plan(read(path("c.pdf")), plan, bleed);
  }
}

TEST_F(RenderCli, ComicWritesSvgAndPng) {
  const std::string example = testing::example_motion().string();
  ASSERT_EQ(
      run_dyncomic({"comic", example, "-o", path("w.svg"), "--layout", "figure-strip"}).exit_code,
      0);
  const std::string svg = read(path("w.svg"));
  EXPECT_TRUE(svg.starts_with("<?xml")) << svg.substr(0, 40);
  if (testing::expect_tool("rsvg-convert")) {
    EXPECT_EQ(
        testing::run_tool("rsvg-convert -o '" + path("w.svg.png") + "' '" + path("w.svg") + "'")
            .exit_code,
        0);
  }
  ASSERT_EQ(run_dyncomic({"comic", example, "-o", path("w.png"), "--dpi", "36", "--panels", "3"})
                .exit_code,
            0);
  const std::string png = read(path("w.png"));
  ASSERT_GT(png.size(), 24u);
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 298);  // A4 at 36 dpi: 8.27 in × 36
  EXPECT_EQ(be32(20), 421);
}

TEST_F(RenderCli, ComicIsByteIdenticalAndTakesAJapaneseTitle) {
  const std::string example = testing::example_motion().string();
  const std::string title = "\xE6\xAD\xA9\xE3\x81\x8F\xE4\xBA\xBA";  // 歩く人
  for (const char* name : {"a.pdf", "b.pdf", "a.svg", "b.svg"})
    ASSERT_EQ(run_dyncomic({"comic", example, "-o", path(name), "--title", title}).exit_code, 0);
  EXPECT_EQ(read(path("a.pdf")), read(path("b.pdf")));
  EXPECT_EQ(read(path("a.svg")), read(path("b.svg")));
  const testing::PdfInfo info = testing::read_pdf(read(path("a.pdf")));
  EXPECT_EQ(info.title, title);
  EXPECT_NE(info.pages.at(0).text.find(title), std::string::npos);
}

TEST_F(RenderCli, ComicFailuresLeaveNoOutput) {
  const std::string example = testing::example_motion().string();
  const std::string layout = write("bad.xml", "<layout>\n  <panels height=\"-4mm\"/>\n</layout>\n");
  const auto bad_layout = run_dyncomic({"comic", example, "-o", path("x.pdf"), "--layout", layout});
  EXPECT_EQ(bad_layout.exit_code, 1);
  EXPECT_TRUE(std::regex_search(
      bad_layout.err,
      std::regex("^" + std::regex_replace(layout, std::regex("[.]"), "[.]") + ":2:[0-9]+: ")))
      << bad_layout.err;
  EXPECT_FALSE(fs::exists(path("x.pdf")));
  const std::string motion =
      write("broken.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n}\nMOTION\nFrames: x\n");
  const std::string existing = write("keep.pdf", "old bytes");
  const auto bad_motion = run_dyncomic({"comic", motion, "-o", existing, "--plan", path("p.json")});
  EXPECT_EQ(bad_motion.exit_code, 1);
  EXPECT_EQ(bad_motion.err, motion + ":7:9: expected a frame count after 'Frames:', found 'x'\n");
  EXPECT_EQ(read(existing), "old bytes");
  EXPECT_FALSE(fs::exists(path("p.json")));
  EXPECT_EQ(run_dyncomic({"comic", example, "-o", path("x.tiff")}).exit_code, 2);
  EXPECT_EQ(run_dyncomic({"comic", example}).exit_code, 2);
  EXPECT_FALSE(fs::exists(path("x.tiff")));
}

}  // namespace
}  // namespace dyncomic
