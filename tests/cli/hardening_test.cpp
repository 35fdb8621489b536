// Hostile inputs through the command, as a user meets them: every resource
// bound of docs/limits.md is hit and answered in seconds with a one-line
// message (or the comic is made within the page), and text that goes out —
// titles, file names, joint names — keeps SVG well-formed, JSON valid and
// PDF text extractable, whatever bytes came in.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "support/pdf_inspect.h"
#include "support/run_command.h"
#include "support/shared_data.h"
#include "support/temp_folder_test.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;
using testing::run_dyncomic;

// Every case here must be answered in this long, sanitizers included.
constexpr int kSeconds = 60;
// U+FFFD, the visible replacement of what is not UTF-8.
constexpr std::string_view kReplacement = "\xEF\xBF\xBD";

const std::string kExample = testing::example_motion().string();

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

class Hardening : public testing::TempFolderTest {
 protected:
  // The shipped a4-storyboard layout with `from` replaced by `to`.
  std::string layout_with(const std::string& from, const std::string& to) const {
    std::string text = read_file(fs::path(DYNCOMIC_SOURCE_DIR) / "layouts" / "a4-storyboard.xml");
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }
  std::string template_with(const std::string& from, const std::string& to) const {
    std::string text = read_file(fs::path(DYNCOMIC_SOURCE_DIR) / "templates" / "classic.xml");
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }
};

// A BVH of `subjects` ROOTs, each a chain of `joints` joints (and an end
// site), `frames` frames of slowly turning joints.
std::string bvh_of(int subjects, int joints, int frames) {
  std::string text = "HIERARCHY\n";
  for (int s = 0; s < subjects; ++s) {
    text += "ROOT s" + std::to_string(s) + "_0\n{\nOFFSET " + std::to_string(s * 50) +
            " 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
    for (int j = 1; j < joints; ++j)
      text += "JOINT s" + std::to_string(s) + "_" + std::to_string(j) +
              "\n{\nOFFSET 0 10 1\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    text += "End Site\n{\nOFFSET 0 10 0\n}\n";
    for (int j = 0; j < joints; ++j) text += "}\n";
  }
  text += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.033333\n";
  for (int f = 0; f < frames; ++f) {
    std::string line;
    for (int s = 0; s < subjects; ++s) {
      line += std::to_string(s * 50 + f) + " 0 0 0 0 0";
      for (int j = 1; j < joints; ++j) line += " " + std::to_string(f % 30) + " 0 " + "0";
      line += s + 1 < subjects ? " " : "\n";
    }
    text += line;
  }
  return text;
}

TEST_F(Hardening, TenThousandJointsAreRefusedAtTheJointOverTheLimit) {
  write_file(path("chain.bvh"), bvh_of(1, 10000, 30));
  const auto result = run_dyncomic({"comic", path("chain.bvh"), "-o", path("c.pdf")}, "", kSeconds);
  EXPECT_EQ(result.exit_code, 1);
  // The 1025th joint: the ROOT takes lines 2-5, each JOINT four more, from line 6.
  EXPECT_EQ(result.err.rfind(path("chain.bvh") + ":4098:", 0), 0u) << result.err;
  EXPECT_NE(result.err.find("more than 1024 joints (end sites included)"), std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(path("c.pdf")));
}

TEST_F(Hardening, TwoHundredSubjectsAreRefusedOrDrawn) {
  // 200 subjects of 25 joints: 5200 joints with their end sites, refused.
  write_file(path("crowd.bvh"), bvh_of(200, 25, 30));
  auto result = run_dyncomic({"comic", path("crowd.bvh"), "-o", path("crowd.pdf")}, "", kSeconds);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("more than 1024 joints"), std::string::npos) << result.err;
  // 200 subjects of 4 joints (1000 with end sites): within the limit, drawn.
  write_file(path("small.bvh"), bvh_of(200, 4, 30));
  result = run_dyncomic({"comic", path("small.bvh"), "-o", path("small.pdf")}, "", kSeconds);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(read_file(path("small.pdf")).rfind("%PDF-", 0), 0u);
}

TEST_F(Hardening, AMillionRowsOrPanelsAreRefused) {
  write_file(path("rows.xml"), layout_with("rows=\"auto\"", "rows=\"1000000\""));
  auto result = run_dyncomic({"comic", kExample, "--layout", path("rows.xml"), "-o", path("r.pdf")},
                             "", kSeconds);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err.rfind(path("rows.xml") + ":6:", 0), 0u) << result.err;
  EXPECT_NE(result.err.find("'1000000' is out of range"), std::string::npos) << result.err;
  result =
      run_dyncomic({"comic", kExample, "--panels", "1000000", "-o", path("p.pdf")}, "", kSeconds);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--panels 1000000"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(path("r.pdf")));
  EXPECT_FALSE(fs::exists(path("p.pdf")));
}

// The most panels a row can take: 1 pt panels without gutters on a 200 in
// page. Every panel stays inside the page's content box.
TEST_F(Hardening, TheNarrowestPanelsStayOnThePage) {
  std::string layout = layout_with("<page size=\"A4\" orientation=\"portrait\"/>",
                                   "<page width=\"200in\" height=\"200in\"/>");
  const std::string panels = "height=\"40mm\" max-height=\"120mm\" gutter=\"3.5mm\"";
  layout.replace(layout.find(panels), panels.size(), "height=\"1pt\" gutter=\"0pt\"");
  write_file(path("narrow.xml"), layout);
  const auto result = run_dyncomic({"comic", kExample, "--layout", path("narrow.xml"), "--panels",
                                    "27", "-o", path("n.pdf"), "--plan", path("n.json")},
                                   "", kSeconds);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto plan = nlohmann::json::parse(read_file(path("n.json")));
  const double width = plan["page"]["width"], height = plan["page"]["height"];
  int count = 0;
  for (const auto& page : plan["pages"]) {
    for (const auto& row : page["rows"]) {
      for (const auto& panel : row["panels"]) {
        const double x = panel["x"], y = panel["y"], w = panel["w"], h = panel["h"];
        EXPECT_GE(x, 0);
        EXPECT_GE(y, 0);
        EXPECT_LE(x + w, width + 1e-6);
        EXPECT_LE(y + h, height + 1e-6);
        ++count;
      }
    }
  }
  EXPECT_EQ(count, 27);
}

// A caption of one 100,000-character word, one of 20,000 words: shaped
// into their bands in bounded time, cut with "…"; a 10 MB header: refused.
TEST_F(Hardening, HugeCaptionsAndHeadersAreShapedInTheirBands) {
  const std::string caption =
      "text=\"#{panel}  frames {first}–{last}&#10;{timecode}  {time}&#10;{note}\"";
  std::string words;
  for (int i = 0; i < 20000; ++i) words += "word ";
  const struct {
    std::string name, layout;
  } cases[] = {
      {"word", layout_with(caption, "text=\"" + std::string(100000, 'W') + "\"")},
      {"words", layout_with(caption, "text=\"" + words + "\"")},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    write_file(path(c.name + ".xml"), c.layout);
    const auto result = run_dyncomic(
        {"comic", kExample, "--layout", path(c.name + ".xml"), "-o", path(c.name + ".pdf")}, "",
        kSeconds);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const testing::PdfInfo pdf = testing::read_pdf(read_file(path(c.name + ".pdf")));
    ASSERT_EQ(pdf.pages.size(), 1u);
    EXPECT_NE(pdf.pages[0].text.find("…"), std::string::npos);
    // Every character is drawn on the page.
    for (const auto& ch : pdf.pages[0].chars) {
      EXPECT_GE(ch.box.x, 0);
      EXPECT_LE(ch.box.x + ch.box.w, pdf.pages[0].width + 0.5);
    }
  }
  // A 100,000-character --title: the header line of every page, cut too.
  const auto result = run_dyncomic(
      {"comic", kExample, "--title", std::string(100000, 'T'), "-o", path("title.pdf")}, "",
      kSeconds);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  // A 10 MB header is refused where it stands (kMaxTextBytes), before any
  // shaping: no output.
  write_file(path("header.xml"), layout_with("<left>{title}</left>",
                                             "<left>" + std::string(10 << 20, 'H') + "</left>"));
  const auto header = run_dyncomic(
      {"comic", kExample, "--layout", path("header.xml"), "-o", path("header.pdf")}, "", kSeconds);
  EXPECT_EQ(header.exit_code, 1);
  EXPECT_NE(header.err.find("header.xml:"), std::string::npos) << header.err;
  EXPECT_NE(header.err.find(": text of 10485760 bytes in <left>: at most 1048576\n"),
            std::string::npos)
      << header.err;
  EXPECT_FALSE(fs::exists(path("header.pdf")));
}

TEST_F(Hardening, TemplatesWithTenMegabyteStrings) {
  // A 10 MB description or font name: refused at its attribute (kMaxTextBytes,
  // docs/limits.md), in a one-line message, with no output.
  const std::string description =
      "description=\"Comic look: ink frames, Comic Neue, red and blue motion lines\"";
  const std::string font = "file=\"comic-neue/ComicNeue-Regular.otf\"";
  const struct {
    std::string name, from, attribute, where;
  } cases[] = {{"long", description, "description", ":4:26: "}, {"font", font, "file", ":18:10: "}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    write_file(path(c.name + ".xml"),
               template_with(c.from, c.attribute + "=\"" + std::string(10 << 20, 'x') + "\""));
    const auto result = run_dyncomic(
        {"comic", kExample, "--template", path(c.name + ".xml"), "-o", path(c.name + ".pdf")}, "",
        kSeconds);
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_EQ(result.err,
              path(c.name + ".xml") + c.where + "a value of 10485760 bytes: at most 1048576\n");
    EXPECT_FALSE(fs::exists(path(c.name + ".pdf")));
  }
  // A 100 KB font name (within the limit): a short message quoting its start.
  write_file(path("font.xml"), template_with(font, "file=\"" + std::string(100000, 'f') + "\""));
  const auto result = run_dyncomic(
      {"comic", kExample, "--template", path("font.xml"), "-o", path("font.pdf")}, "", kSeconds);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err.rfind(path("font.xml") + ":18:", 0), 0u) << result.err.substr(0, 200);
  EXPECT_LT(result.err.size(), 400u);
  EXPECT_NE(result.err.find("'" + std::string(60, 'f') + "…' not found"), std::string::npos)
      << result.err.substr(0, 200);
  EXPECT_FALSE(fs::exists(path("font.pdf")));
}

TEST_F(Hardening, ALayoutThatIsNotUtf8IsRefusedWhereItBreaks) {
  write_file(path("latin1.xml"),
             layout_with("<left>{title}</left>", "<left>Caf\xE9 {title}</left>"));
  const auto result = run_dyncomic(
      {"comic", kExample, "--layout", path("latin1.xml"), "-o", path("l.pdf")}, "", kSeconds);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err,
            path("latin1.xml") + ":10:14: invalid UTF-8 (the file must be UTF-8 text)\n");
}

// Markup, CDATA ends, quotes, an invalid byte, a lone surrogate (as CESU
// bytes) and a bidi override: in the file name, the title and joint names.
const std::string kHostile = "<script>&]]>\"'\xFF\xED\xA0\x80\xE2\x80\xAE";

TEST_F(Hardening, HostileTitlesAndFileNamesKeepTheSvgWellFormed) {
  const std::string motion = path("walk" + kHostile + ".bvh");
  fs::copy_file(kExample, motion);
  const auto result = run_dyncomic(
      {"comic", motion, "--title", "T" + kHostile + std::string(10000, 'w'), "-o", path("c.svg")},
      "", kSeconds);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string svg = read_file(path("c.svg"));
  pugi::xml_document document;
  const pugi::xml_parse_result parsed = document.load_string(svg.c_str());
  ASSERT_TRUE(parsed) << parsed.description() << " at " << parsed.offset;
  const std::string title = document.child("svg").child("title").text().get();
  EXPECT_EQ(title.rfind("T<script>&]]>\"'", 0), 0u) << title.substr(0, 40);
  EXPECT_NE(title.find(kReplacement), std::string::npos);
  EXPECT_EQ(title.find('\xFF'), std::string::npos);
}

TEST_F(Hardening, HostileTitlesAndFileNamesKeepThePdfReadable) {
  const std::string motion = path("walk" + kHostile + ".bvh");
  fs::copy_file(kExample, motion);
  const auto result =
      run_dyncomic({"comic", motion, "--title", "T" + kHostile, "-o", path("c.pdf")}, "", kSeconds);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const testing::PdfInfo pdf = testing::read_pdf(read_file(path("c.pdf")));
  ASSERT_EQ(pdf.pages.size(), 1u);
  // The metadata: the title as given, what is not UTF-8 replaced visibly.
  EXPECT_EQ(pdf.title.rfind("T<script>&]]>\"'", 0), 0u) << pdf.title;
  EXPECT_NE(pdf.title.find(kReplacement), std::string::npos) << pdf.title;
  // The page: the header's title is extractable text.
  EXPECT_NE(pdf.pages[0].text.find("T<script>&]]>"), std::string::npos) << pdf.pages[0].text;
}

// A catalog manifest whose every field is hostile: the SVG book stays
// well-formed, the PDF book's outline and text keep the title, what is not
// UTF-8 is replaced visibly.
TEST_F(Hardening, HostileManifestFieldsKeepTheCatalogWellFormed) {
  fs::copy_file(kExample, path("walk.bvh"));
  std::string quoted = "T" + kHostile;
  for (std::size_t at = quoted.find('"'); at != std::string::npos; at = quoted.find('"', at + 2))
    quoted.insert(at, 1, '"');
  write_file(path("library.csv"), "path,title,description,tags,\"notes" + quoted + "\"\n" +
                                      "walk.bvh,\"" + quoted + "\",\"" + quoted + "\",\"" + quoted +
                                      "\",\"" + quoted + std::string(10000, 'w') + "\"\n");
  for (const char* book : {"book.svg", "book.pdf"}) {
    const auto result =
        run_dyncomic({"catalog", "--manifest", path("library.csv"), "--no-cache", "-o", path(book)},
                     "", kSeconds);
    ASSERT_EQ(result.exit_code, 0) << book << ": " << result.err;
  }
  const std::string svg = read_file(path("book.svg"));
  pugi::xml_document document;
  const pugi::xml_parse_result parsed = document.load_string(svg.c_str());
  ASSERT_TRUE(parsed) << parsed.description() << " at " << parsed.offset;
  EXPECT_EQ(svg.find('\xFF'), std::string::npos);
  const testing::PdfInfo pdf = testing::read_pdf(read_file(path("book.pdf")));
  ASSERT_FALSE(pdf.pages.empty());
  bool in_outline = false;
  for (const std::string& entry : pdf.outline)
    in_outline = in_outline || (entry.rfind("T<script>&]]>\"'", 0) == 0 &&
                                entry.find(kReplacement) != std::string::npos);
  EXPECT_TRUE(in_outline);
  std::string text;
  for (const auto& page : pdf.pages) text += page.text;
  EXPECT_NE(text.find("T<script>&]]>"), std::string::npos);
}

TEST_F(Hardening, JointNamesThatAreNotUtf8AreReplacedInJson) {
  std::string bvh = read_file(kExample);
  bvh.replace(bvh.find("JOINT Spine"), 11, "JOINT Sp\xFFine" + kHostile);
  write_file(path("names.bvh"), bvh);
  const struct {
    std::vector<std::string> args;
    std::string output;
  } cases[] = {
      {{"poses", path("names.bvh"), "--format", "json", "-o", path("poses.json")}, "poses.json"},
      {{"tree", path("names.bvh"), "--json", path("tree.json"), "--scenes"}, "tree.json"},
      {{"info", path("names.bvh"), "--json"}, ""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args[0]);
    const auto result = run_dyncomic(c.args, "", kSeconds);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const std::string text = c.output.empty() ? result.out : read_file(path(c.output));
    nlohmann::json json;
    ASSERT_NO_THROW(json = nlohmann::json::parse(text));
    if (c.args[0] == "poses") {  // the tree names joints by index
      EXPECT_NE(text.find("Sp\xEF\xBF\xBDine<script>"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace dyncomic
