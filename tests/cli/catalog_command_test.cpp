// `dyncomic catalog` run as a user runs it, on the real motions of
// ../shared/data: a book whose index, outline and text name every motion
// once, rows that are full-frame comics, bad files left out and listed, the
// same bytes for any -j and with or without the tree cache.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/pdf_inspect.h"
#include "support/run_command.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

namespace fs = std::filesystem;
using testing::run_dyncomic;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh folder of this test's own.
fs::path temp_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("dyncomic-catalog-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The CMU motions of ../shared/data (eight files, seconds to build).
std::vector<std::string> cmu_folders() {
  return {(testing::shared_data_dir() / "cmu-131").string(),
          (testing::shared_data_dir() / "cmu-cc").string()};
}

// Every motion of a --plan: its panels tile its frames, from the first to the last.
void expect_full_frame_rows(const nlohmann::json& plan) {
  for (const nlohmann::json& motion : plan["motions"]) {
    SCOPED_TRACE(motion["path"].get<std::string>());
    int next = 0;
    ASSERT_FALSE(motion["panels"].empty());
    for (const nlohmann::json& panel : motion["panels"]) {
      EXPECT_EQ(panel["first"].get<int>(), next);
      next = panel["last"].get<int>() + 1;
    }
    EXPECT_EQ(next, motion["frame_count"].get<int>());
    EXPECT_EQ(motion["rows"].get<int>(), 1);
  }
}

// The page number the index gives for `title`: the digits drawn at the
// right of the page on the line where the title is drawn (-1: not found).
int index_page_of(const testing::PdfInfo& pdf, int index_pages, const std::string& title) {
  const std::string wanted = testing::squeeze(title);
  for (int p = 0; p < index_pages; ++p) {
    const testing::PdfPageInfo& page = pdf.pages[static_cast<std::size_t>(p)];
    std::vector<const testing::PdfCharBox*> chars;
    for (const testing::PdfCharBox& c : page.chars)
      if (testing::squeeze(c.text) != "") chars.push_back(&c);
    for (std::size_t start = 0; start + wanted.size() <= chars.size(); ++start) {
      std::string text;
      std::size_t end = start;
      while (end < chars.size() && text.size() < wanted.size()) text += chars[end++]->text;
      if (text != wanted) continue;
      // The whole title, not the start of a longer one on its line.
      const double y = chars[start]->box.y + chars[start]->box.h / 2;
      if (end < chars.size() && std::abs(chars[end]->box.y + chars[end]->box.h / 2 - y) < 2 &&
          chars[end]->box.x < page.width * 0.75)
        continue;
      std::vector<std::pair<double, char>> digits;
      for (const testing::PdfCharBox& c : page.chars)
        if (c.text.size() == 1 && std::isdigit(static_cast<unsigned char>(c.text[0])) &&
            c.box.x > page.width * 0.75 && std::abs(c.box.y + c.box.h / 2 - y) < 2)
          digits.emplace_back(c.box.x, c.text[0]);
      std::sort(digits.begin(), digits.end());
      std::string number;
      for (const auto& [x, digit] : digits) number += digit;
      return number.empty() ? -1 : std::stoi(number);
    }
  }
  return -1;
}

// The book names every motion once: an outline entry each, its title on the
// page the index gives, that page holding its row.
void expect_book(const std::string& pdf_path, const nlohmann::json& plan) {
  const testing::PdfInfo pdf = testing::read_pdf(read_file(pdf_path));
  ASSERT_EQ(static_cast<int>(pdf.pages.size()), plan["pages"].get<int>());
  std::map<std::string, int> outline;
  for (const std::string& entry : pdf.outline) ++outline[entry];
  const int index_pages = plan["index_pages"].get<int>();
  for (const nlohmann::json& motion : plan["motions"]) {
    const std::string title = motion["title"];
    SCOPED_TRACE(title);
    EXPECT_EQ(outline[title], 1) << "outline entries";
    const int page = motion["page"].get<int>();
    ASSERT_GT(page, index_pages);
    ASSERT_LE(page, static_cast<int>(pdf.pages.size()));
    // The title is text on its page (a viewer's search finds it) ...
    EXPECT_NE(testing::squeeze(pdf.pages[static_cast<std::size_t>(page - 1)].text)
                  .find(testing::squeeze(title)),
              std::string::npos);
    // ... and the index gives that page: the number at the right of its line.
    EXPECT_EQ(index_page_of(pdf, index_pages, title), page);
  }
  std::set<std::string> paths;
  for (const nlohmann::json& motion : plan["motions"])
    EXPECT_TRUE(paths.insert(motion["path"].get<std::string>()).second)
        << "twice: " << motion["path"];
}

void expect_clean_pdf(const std::string& pdf_path) {
  if (!testing::expect_tool("qpdf") || !testing::expect_tool("pdffonts")) return;
  const testing::ToolResult check = testing::run_tool("qpdf --check '" + pdf_path + "'");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  const std::vector<testing::PdfFont> fonts = testing::pdf_fonts(pdf_path);
  EXPECT_FALSE(fonts.empty());
  for (const testing::PdfFont& font : fonts) {
    EXPECT_TRUE(font.embedded) << font.name;
    EXPECT_NE(font.type, "Type 3") << font.name;
  }
}

TEST(CatalogCommand, FoldersMakeABookOfEveryMotionOnce) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const fs::path dir = temp_dir("folders");
  std::vector<std::string> args = {"catalog"};
  for (const std::string& folder : cmu_folders()) args.push_back(folder);
  for (const char* arg : {"--group-by", "folder", "--no-cache", "--quiet", "-j", "2"})
    args.push_back(arg);
  args.insert(args.end(),
              {"-o", (dir / "book.pdf").string(), "--plan", (dir / "plan.json").string()});
  const testing::CommandResult run = run_dyncomic(args);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");  // --quiet
  const nlohmann::json plan = nlohmann::json::parse(read_file(dir / "plan.json"));
  ASSERT_EQ(plan["motions"].size(), 8u);
  EXPECT_TRUE(plan["not_included"].empty());
  expect_full_frame_rows(plan);
  expect_book((dir / "book.pdf").string(), plan);
  expect_clean_pdf((dir / "book.pdf").string());
  fs::remove_all(dir);
}

// A manifest with titles, descriptions and tags of motions from several
// folders of ../shared/data; sections by tag, titles searched for.
TEST(CatalogCommand, AManifestGivesTitlesTagsAndSections) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const fs::path dir = temp_dir("manifest");
  const fs::path data = testing::shared_data_dir();
  {
    std::ofstream csv(dir / "library.csv");
    csv << "path,title,description,tags,performer\n";
    const fs::path rel = fs::relative(data, dir);
    csv << (rel / "cmu-131/131_01.bvh").string()
        << ",Walk forward,\"A walk, then a turn\",walk,CMU 131\n";
    csv << (rel / "cmu-131/131_03.bvh").string() << ",Walk back,,walk,CMU 131\n";
    csv << (rel / "cmu-cc/002_01.bvh").string() << ",Boxing jab,Three jabs,box,CMU 2\n";
    csv << (rel / "bandai-1/data/dataset-1_kick_normal_001.bvh").string()
        << ",Kick (normal),,kick,Bandai Namco\n";
    csv << (rel / "zup/131_02_zup.bvh").string() << ",Walk z-up,,walk,CMU 131\n";
  }
  const testing::CommandResult run =
      run_dyncomic({"catalog", "--manifest", (dir / "library.csv").string(), "--group-by", "tags",
                    "--no-cache", "--quiet", "-o", (dir / "book.pdf").string(), "--plan",
                    (dir / "plan.json").string(), "--layout", "letter-catalog"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json plan = nlohmann::json::parse(read_file(dir / "plan.json"));
  ASSERT_EQ(plan["motions"].size(), 5u);
  EXPECT_EQ(plan["sections"], nlohmann::json({"box", "kick", "walk"}));
  EXPECT_EQ(plan["motions"][0]["title"], "Boxing jab");
  expect_full_frame_rows(plan);
  expect_book((dir / "book.pdf").string(), plan);
  const testing::PdfInfo pdf = testing::read_pdf(read_file(dir / "book.pdf"));
  std::string all;
  for (const auto& page : pdf.pages) all += page.text;
  EXPECT_NE(all.find("A walk, then a turn"), std::string::npos);  // the caption band
  EXPECT_NE(all.find("Bandai Namco"), std::string::npos);         // a further column
  for (const char* section : {"box", "kick", "walk"})
    EXPECT_EQ(std::count(pdf.outline.begin(), pdf.outline.end(), section), 1) << section;
  expect_clean_pdf((dir / "book.pdf").string());
  fs::remove_all(dir);
}

// Three malformed files among good ones, and one whose frame rate is
// unusable: the book is written without them, they are listed (stderr, the
// last page, the plan) and the exit status is 1; stderr names the option
// that would read the last one (as the other commands do).
TEST(CatalogCommand, BadFilesAreLeftOutAndListed) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const fs::path dir = temp_dir("bad");
  fs::create_directories(dir / "lib/sub");
  fs::copy_file(testing::shared_data_dir() / "cmu-131/131_01.bvh", dir / "lib/a_good.bvh");
  fs::copy_file(testing::shared_data_dir() / "cmu-cc/002_03.bvh", dir / "lib/sub/b_good.bvh");
  fs::copy_file(testing::shared_data_dir() / "cmu-cc/002_01.bvh", dir / "lib/c_good.bvh");
  std::ofstream(dir / "lib/bad_empty.bvh");
  std::ofstream(dir / "lib/bad_header.bvh") << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n";
  {
    std::string text = read_file(testing::shared_data_dir() / "cmu-cc/002_05.bvh");
    text.replace(text.find("Frame Time:"), 11, "Frame Tme:");
    std::ofstream(dir / "lib/sub/bad_motion.bvh") << text;
    text = read_file(testing::shared_data_dir() / "cmu-cc/002_05.bvh");
    const std::size_t rate = text.find("Frame Time:");
    text.replace(rate, text.find('\n', rate) - rate, "Frame Time: 0");
    std::ofstream(dir / "lib/bad_rate.bvh") << text;
  }
  const std::string pdf = (dir / "book.pdf").string();
  const testing::CommandResult run =
      run_dyncomic({"catalog", (dir / "lib").string(), "--no-cache", "-o", pdf, "--plan",
                    (dir / "plan.json").string()});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  for (const char* bad : {"bad_empty.bvh", "bad_header.bvh", "bad_motion.bvh", "bad_rate.bvh"})
    EXPECT_TRUE(std::regex_search(run.err, std::regex(std::string(bad) + R"(:\d+(:\d+)?: )")))
        << bad << " not reported with its line:\n"
        << run.err;
  EXPECT_TRUE(std::regex_search(run.err, std::regex(R"(bad_rate\.bvh:\d+:[^\n]*\(--fps\)\n)")))
      << run.err;
  // The summary blames no single file.
  EXPECT_NE(run.err.find("dyncomic: catalog: 4 of 7 motions could not be read and were left out "
                         "(listed on the last page)\n"),
            std::string::npos)
      << run.err;
  const nlohmann::json plan = nlohmann::json::parse(read_file(dir / "plan.json"));
  EXPECT_EQ(plan["motions"].size(), 3u);
  EXPECT_EQ(plan["not_included"].size(), 4u);
  const testing::PdfInfo book = testing::read_pdf(read_file(pdf));
  ASSERT_FALSE(book.pages.empty());
  const std::string last = book.pages.back().text;
  EXPECT_NE(last.find("Not included"), std::string::npos);
  for (const char* bad : {"bad_empty.bvh", "bad_header.bvh", "bad_motion.bvh", "bad_rate.bvh"})
    EXPECT_NE(testing::squeeze(last).find(bad), std::string::npos) << bad;
  for (const char* good : {"a_good", "b_good", "c_good"})
    EXPECT_EQ(last.find(good), std::string::npos) << good;
  expect_book(pdf, plan);

  // --strict: stop at the first and write nothing.
  const std::string strict_pdf = (dir / "strict.pdf").string();
  const testing::CommandResult strict =
      run_dyncomic({"catalog", (dir / "lib").string(), "--no-cache", "--strict", "-o", strict_pdf});
  EXPECT_EQ(strict.exit_code, 1);
  EXPECT_FALSE(fs::exists(strict_pdf));
  fs::remove_all(dir);
}

TEST(CatalogCommand, EmptyInputIsAClearError) {
  const fs::path dir = temp_dir("empty");
  std::ofstream(dir / "notes.txt") << "no motion here\n";
  const testing::CommandResult run =
      run_dyncomic({"catalog", dir.string(), "-o", (dir / "book.pdf").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("holds no motion files"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "book.pdf"));
  const testing::CommandResult none = run_dyncomic({"catalog", "-o", (dir / "book.pdf").string()});
  EXPECT_EQ(none.exit_code, 2);
  const testing::CommandResult missing =
      run_dyncomic({"catalog", (dir / "nothing-here").string(), "-o", (dir / "book.pdf").string()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("no such file or folder"), std::string::npos) << missing.err;
  fs::remove_all(dir);
}

TEST(CatalogCommand, AColumnNoMotionHasIsBadUsage) {
  const fs::path dir = temp_dir("column");
  const testing::CommandResult run =
      run_dyncomic({"catalog", testing::example_motion().string(), "--sort", "performer", "-o",
                    (dir / "book.pdf").string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err.rfind("dyncomic: --sort performer: no such column", 0), 0u) << run.err;
  EXPECT_FALSE(fs::exists(dir / "book.pdf"));
  fs::remove_all(dir);
}

// The same bytes with -j 1 and -j 2, without the cache, with it cold and
// warm, and from a cache that `dyncomic tree --cache` filled file by file.
TEST(CatalogCommand, BytesDoNotDependOnWorkersOrTheCache) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const fs::path dir = temp_dir("determinism");
  const auto book = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = {"catalog"};
    for (const std::string& folder : cmu_folders()) args.push_back(folder);
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"-o", (dir / name).string()});
    const testing::CommandResult run = run_dyncomic(args);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return std::make_pair(read_file(dir / name), run.err);
  };
  const std::string cache = (dir / "cache").string();
  const auto serial = book("serial.pdf", {"--no-cache", "-j", "1"});
  const auto parallel = book("parallel.pdf", {"--no-cache", "-j", "2"});
  const auto cold = book("cold.pdf", {"--cache", cache, "-j", "2"});
  const auto warm = book("warm.pdf", {"--cache", cache, "-j", "2"});
  ASSERT_FALSE(serial.first.empty());
  EXPECT_TRUE(serial.first == parallel.first);
  EXPECT_TRUE(serial.first == cold.first);
  EXPECT_TRUE(serial.first == warm.first);
  EXPECT_NE(cold.second.find("(0 trees and 0 drawn rows from the cache)"), std::string::npos)
      << cold.second;
  EXPECT_NE(warm.second.find("(8 trees and 8 drawn rows from the cache)"), std::string::npos)
      << warm.second;
  // An SVG book draws its rows in place: the cache gives it trees only.
  const auto svg = book("warm.svg", {"--cache", cache});
  EXPECT_NE(svg.second.find("(8 trees from the cache)"), std::string::npos) << svg.second;

  // Every motion has its tree's entry and its drawn rows' entry.
  const auto cache_entries = [&](const char* extension) {
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(cache))
      if (entry.path().extension() == extension) found.push_back(entry.path());
    std::sort(found.begin(), found.end());
    return found;
  };
  const std::vector<fs::path> trees = cache_entries(".json"), rows = cache_entries(".pdf");
  ASSERT_EQ(trees.size(), 8u);
  ASSERT_EQ(rows.size(), 8u);

  // A damaged rows entry is drawn again, never trusted: cut short, another
  // key's inside, one byte of its drawing changed, a foreign PDF.
  const std::string whole_rows = read_file(rows[0]);
  std::ofstream(rows[0], std::ios::trunc) << whole_rows.substr(0, whole_rows.size() / 2);
  fs::copy_file(rows[2], rows[1], fs::copy_options::overwrite_existing);
  std::string changed = read_file(rows[3]);
  changed[changed.size() / 2] = static_cast<char>(changed[changed.size() / 2] ^ 1);
  std::ofstream(rows[3], std::ios::trunc | std::ios::binary) << changed;
  std::ofstream(rows[4], std::ios::trunc | std::ios::binary) << read_file(dir / "serial.pdf");
  const auto redrawn = book("redrawn.pdf", {"--cache", cache});
  EXPECT_TRUE(serial.first == redrawn.first);
  EXPECT_NE(redrawn.second.find("(8 trees and 4 drawn rows from the cache)"), std::string::npos)
      << redrawn.second;
  EXPECT_EQ(read_file(rows[0]), whole_rows);  // written whole again

  // A damaged tree entry is rebuilt, never trusted; a foreign one too
  // (the rows, which need no tree when they are in the cache, removed).
  for (const fs::path& entry : rows) fs::remove(entry);
  std::ofstream(trees[0], std::ios::trunc) << "{\"format\": \"dyncomic-tree-cache\", \"tree\": ";
  fs::copy_file(trees[2], trees[1], fs::copy_options::overwrite_existing);  // another key inside
  const auto repaired = book("repaired.pdf", {"--cache", cache});
  EXPECT_TRUE(serial.first == repaired.first);
  EXPECT_NE(repaired.second.find("(6 trees and 0 drawn rows from the cache)"), std::string::npos)
      << repaired.second;

  // A cluster's recipe: one `tree --cache` per file, then one catalog.
  const std::string cluster = (dir / "cluster").string();
  for (const std::string& folder : cmu_folders())
    for (const auto& file : fs::directory_iterator(folder)) {
      const testing::CommandResult job =
          run_dyncomic({"tree", "--cache", cluster, file.path().string()});
      EXPECT_EQ(job.exit_code, 0) << job.err;
    }
  const auto filled = book("cluster.pdf", {"--cache", cluster});
  EXPECT_TRUE(serial.first == filled.first);
  EXPECT_NE(filled.second.find("(8 trees and 0 drawn rows from the cache)"), std::string::npos)
      << filled.second;
  fs::remove_all(dir);
}

// The text of every <script type="application/json" class="dyncomic-row"> of a catalog page.
std::vector<std::string> page_rows(const std::string& html) {
  const std::string open = "<script type=\"application/json\" class=\"dyncomic-row\">";
  std::vector<std::string> rows;
  for (std::size_t at = html.find(open); at != std::string::npos; at = html.find(open, at)) {
    at += open.size();
    rows.push_back(html.substr(at, html.find("</script>", at) - at));
  }
  return rows;
}

TEST(CatalogCommand, ThePageHoldsEachMotionsWholeTreeFromTheBooksComic) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const fs::path dir = temp_dir("page");
  const auto page = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = {"catalog"};
    for (const std::string& folder : cmu_folders()) args.push_back(folder);
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(),
                {"-o", (dir / name).string(), "--plan", (dir / (name + ".json")).string()});
    const testing::CommandResult run = run_dyncomic(args);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.err.find("8 motions on one page"), std::string::npos) << run.err;
    return read_file(dir / name);
  };
  const std::string cache = (dir / "cache").string();
  const std::string serial = page("serial.html", {"--no-cache", "-j", "1"});
  EXPECT_TRUE(serial == page("cold.html", {"--cache", cache, "-j", "2"}));
  EXPECT_TRUE(serial == page("warm.html", {"--cache", cache, "-j", "2"}));
  EXPECT_TRUE(serial == page("format.htm", {"--cache", cache, "--format", "html"}));
  // A row per motion of the book, in its order, starting as its comic.
  const nlohmann::json plan = nlohmann::json::parse(read_file(dir / "serial.html.json"));
  const std::vector<std::string> rows = page_rows(serial);
  ASSERT_EQ(rows.size(), plan["motions"].size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const nlohmann::json& motion = plan["motions"][i];
    SCOPED_TRACE(motion["path"].get<std::string>());
    const nlohmann::json row = nlohmann::json::parse(rows[i]);
    EXPECT_EQ(row["frame_count"], motion["frame_count"]);
    std::vector<int> nodes;
    for (const nlohmann::json& panel : motion["panels"]) nodes.push_back(panel["node"]);
    EXPECT_EQ(row["first_view"].get<std::vector<int>>(), nodes);
    // The whole tree: every node, so every length from 1 to the leaves.
    const std::size_t count = row["nodes"].size();
    EXPECT_EQ(row["order"].size(), (count - 1) / 2);
    EXPECT_EQ(row["root"].get<std::size_t>(), count - 1);
  }
  EXPECT_EQ(serial.find("https://"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dyncomic
