// `dyncomic demo` and `dyncomic timebar` run as a user runs them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "pdf_inspect.h"
#include "support/run_command.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;
using testing::run_dyncomic;

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("dyncomic-render-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return path(name);
  }
  static std::string read(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  fs::path dir_;
};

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
    return (static_cast<unsigned char>(png.out[at]) << 24) | (static_cast<unsigned char>(png.out[at + 1]) << 16) |
           (static_cast<unsigned char>(png.out[at + 2]) << 8) | static_cast<unsigned char>(png.out[at + 3]);
  };
  EXPECT_EQ(be32(16), 248);
  EXPECT_EQ(be32(20) % 351, 0);
}

TEST_F(RenderCli, JapaneseTitle) {
  const std::string title = "\xE6\xAD\xA9\xE3\x81\x84\xE3\x81\xA6\xE6\x89\x8B\xE3\x82\x92\xE6\x8C\xAF\xE3\x82\x8B";
  ASSERT_EQ(run_dyncomic({"demo", "-o", path("ja.pdf"), "--title", title}).exit_code, 0);
  const testing::PdfInfo info = testing::read_pdf(read(path("ja.pdf")));
  EXPECT_EQ(info.title, title);
  ASSERT_FALSE(info.pages.empty());
  EXPECT_NE(info.pages[0].text.find(title), std::string::npos);
}

// A malformed layout or template: exit 1, "file:line:col: message", and no
// output file — an existing one stays as it was.
TEST_F(RenderCli, MalformedLayoutOrTemplate) {
  const std::string layout = write("bad-layout.xml", "<layout>\n  <page size=\"A4\" colour=\"red\"/>\n</layout>\n");
  const std::string look = write("bad-template.xml", "<template>\n<figure width=\"thick\"/>\n</template>\n");
  const auto bad_layout = run_dyncomic({"demo", "-o", path("x.pdf"), "--layout", layout});
  EXPECT_EQ(bad_layout.exit_code, 1);
  EXPECT_TRUE(bad_layout.err.starts_with(layout + ":2:19: unknown attribute 'colour' on <page>")) << bad_layout.err;
  EXPECT_FALSE(fs::exists(path("x.pdf")));

  const std::string existing = write("keep.pdf", "old bytes");
  const auto bad_template = run_dyncomic({"demo", "-o", existing, "--template", look});
  EXPECT_EQ(bad_template.exit_code, 1);
  EXPECT_TRUE(bad_template.err.starts_with(look + ":2:9: 'thick' is no length")) << bad_template.err;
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
  const auto svg = run_dyncomic({"timebar", motion, "-o", path("bar.svg"), "--width", "120mm", "--template", "paper"});
  ASSERT_EQ(svg.exit_code, 0) << svg.err;
  EXPECT_NE(read(path("bar.svg")).find("width=\"340.157"), std::string::npos);
}

// A bad motion: exit 1, the file and line of the problem, no output.
TEST_F(RenderCli, TimebarBadMotion) {
  const std::string motion = write("broken.bvh",
                                   "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n"
                                   "}\nMOTION\nFrames: 2\nFrame Time: 0.0333\n0 0 0\n0 0\n");
  const auto result = run_dyncomic({"timebar", motion, "-o", path("bar.pdf")});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(std::regex_search(result.err, std::regex("^" + std::regex_replace(motion, std::regex("[.]"), "[.]") + ":[0-9]+")))
      << result.err;
  EXPECT_FALSE(fs::exists(path("bar.pdf")));
  EXPECT_EQ(run_dyncomic({"timebar", motion, "-o", path("bar.pdf"), "--width", "12qq"}).exit_code, 2);
  EXPECT_EQ(run_dyncomic({"timebar", motion, "-o", path("bar.pdf"), "--width", "5mm"}).exit_code, 2);
}

}  // namespace
}  // namespace dyncomic
