// `dyncomic comic MOTION --plan FILE` run the way a user runs it: the plan's
// JSON, its modes, lengths with units, and its errors.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dyncomic/document/timebar_document.h"
#include "dyncomic/layout/resources.h"
#include "dyncomic/page/length.h"

#include "compose/brute_force.h"
#include "support/run_command.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

using nlohmann::json;
using testing::run_dyncomic;

const std::string kExample = testing::example_motion().string();

std::string real_motion(const std::string& relative) {
  return (testing::shared_data_dir() / relative).string();
}

// The plan of `args` (after "comic MOTION --plan -"), parsed; fails the test on a non-zero exit.
json plan_of(const std::string& motion, std::vector<std::string> args) {
  std::vector<std::string> command = {"comic", motion, "--plan", "-"};
  command.insert(command.end(), args.begin(), args.end());
  const auto result = run_dyncomic(command);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  if (result.exit_code != 0) return json::object();
  return json::parse(result.out);
}

int leaf_count(const std::string& motion, std::vector<std::string> args = {}) {
  std::vector<std::string> command = {"tree", motion, "--json", "-"};
  command.insert(command.end(), args.begin(), args.end());
  const auto result = run_dyncomic(command);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  const json tree = json::parse(result.out);
  int leaves = 0;
  for (const json& node : tree["nodes"]) leaves += node["children"].empty();
  return leaves;
}

// What every plan must be: panels that, page by page, row by row, tile frames
// [0, frames) in order; rectangles (panels and caption bands of 14 pt under
// them) inside the margins, none overlapping. Returns the panel count.
int expect_valid_plan(const json& plan, int frames) {
  const json& page = plan["page"];
  const double width = page["width"], height = page["height"];
  const double top = page["margins"][0], right = page["margins"][1];
  const double bottom = page["margins"][2], left = page["margins"][3];
  constexpr double kCaption = 14, kTolerance = 1e-6;
  int next = 0, panels = 0;
  for (const json& p : plan["pages"]) {
    EXPECT_FALSE(p["rows"].empty());
    std::vector<std::array<double, 4>> rects;  // x, y, w, h (panel with its caption)
    for (const json& row : p["rows"]) {
      EXPECT_FALSE(row["panels"].empty());
      for (const json& panel : row["panels"]) {
        ++panels;
        EXPECT_EQ(panel["first"], next);
        next = panel["last"].get<int>() + 1;
        const double x = panel["x"], y = panel["y"], w = panel["w"], h = panel["h"];
        EXPECT_EQ(y, row["y"].get<double>());
        EXPECT_EQ(h, row["height"].get<double>());
        EXPECT_GT(w, 0);
        EXPECT_GT(panel["natural_w"].get<double>(), 0);
        EXPECT_GE(x, left - kTolerance);
        EXPECT_LE(x + w, left + row["width"].get<double>() + kTolerance);
        EXPECT_LE(x + w, width - right + kTolerance);
        EXPECT_GE(y, top - kTolerance);
        EXPECT_LE(y + h + kCaption, height - bottom + kTolerance);
        for (const auto& [ox, oy, ow, oh] : rects) {
          const bool overlap = x + kTolerance < ox + ow && ox + kTolerance < x + w &&
                               y + kTolerance < oy + oh && oy + kTolerance < y + h + kCaption;
          EXPECT_FALSE(overlap) << "panel at " << x << ", " << y;
        }
        rects.push_back({x, y, w, h + kCaption});
      }
    }
  }
  EXPECT_EQ(next, frames);
  return panels;
}

TEST(ComicCommand, HelpExplainsEveryOption) {
  const auto result = run_dyncomic({"comic", "--help"});
  ASSERT_EQ(result.exit_code, 0);
  for (const char* text :
       {"MOTION", "--plan FILE", "--panels N", "--threshold T", "--fit", "--timebar WIDTH",
        "--page WxH", "--frames", "--up", "297mm", "11in", "612pt", "A4-landscape",
        "standard output", "§6.1", "§6.2", "§6.3", "docs/composition.md"}) {
    EXPECT_NE(result.out.find(text), std::string::npos) << text << " missing from\n" << result.out;
  }
}

TEST(ComicCommand, PanelsGivesExactlyNPanelsForEveryN) {
  const int leaves = leaf_count(kExample);
  ASSERT_GT(leaves, 3);
  for (int n = 1; n <= leaves; ++n) {
    SCOPED_TRACE("--panels " + std::to_string(n));
    const json plan = plan_of(kExample, {"--panels", std::to_string(n)});
    EXPECT_EQ(plan["mode"], "panels");
    EXPECT_EQ(expect_valid_plan(plan, 780), n);
    EXPECT_FALSE(plan.contains("row_cost"));
  }
  const auto too_many =
      run_dyncomic({"comic", kExample, "--plan", "-", "--panels", std::to_string(leaves + 1)});
  EXPECT_EQ(too_many.exit_code, 2);
  EXPECT_EQ(too_many.err, "dyncomic: --panels " + std::to_string(leaves + 1) +
                              ": the motion's snapshot tree has " + std::to_string(leaves) +
                              " leaves, so 1 to " + std::to_string(leaves) + " panels\n");
  EXPECT_EQ(too_many.out, "");
}

TEST(ComicCommand, EveryModeOnRealMotions) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  for (const char* relative : {"cmu-131/131_03.bvh", "cmu-cc/005_02.bvh",
                               "bandai-1/data/dataset-1_dance-short_normal_001.bvh"}) {
    SCOPED_TRACE(relative);
    const std::string motion = real_motion(relative);
    const auto info = run_dyncomic({"info", "--json", motion});
    const int frames = json::parse(info.out)["frames"];
    for (const auto& [args, mode] : std::vector<std::pair<std::vector<std::string>, std::string>>{
             {{}, "default"},
             {{"--threshold", "0.1"}, "threshold"},
             {{"--fit"}, "fit"},
             {{"--fit", "--page", "A3-landscape"}, "fit"},
             {{"--panels", "7", "--page", "105mmx148mm"}, "panels"},
             {{"--timebar", "180mm"}, "timebar"}}) {
      SCOPED_TRACE(mode);
      const json plan = plan_of(motion, args);
      EXPECT_EQ(plan["mode"], mode);
      const int panels = expect_valid_plan(plan, frames);
      if (mode == "panels") {
        EXPECT_EQ(panels, 7);
      }
    }
  }
}

TEST(ComicCommand, FitRowCostIsTheOptimumOfThePlansNaturalWidths) {
  // Pages and parts of the motion small enough for the brute force (≤ 14 panels).
  for (const auto& [page, frames] :
       std::vector<std::pair<std::string, std::string>>{{"A6", "0:779"},
                                                        {"A5", "0:299"},
                                                        {"A4", "0:299"},
                                                        {"Letter-landscape", "200:499"},
                                                        {"300ptx400pt", "0:779"}}) {
    SCOPED_TRACE(page + " " + frames);
    const json plan = plan_of(kExample, {"--fit", "--page", page, "--frames", frames});
    ASSERT_EQ(plan["pages"].size(), 1u);
    std::vector<double> natural;
    int rows = 0;
    double width = 0;
    for (const json& row : plan["pages"][0]["rows"]) {
      ++rows;
      width = row["width"];
      for (const json& panel : row["panels"]) natural.push_back(panel["natural_w"]);
    }
    ASSERT_LE(natural.size(), 14u) << "too many panels for the brute force";
    const double optimum = testing::brute_force_cost(natural, plan["page"]["gutter"], width, rows);
    EXPECT_NEAR(plan["row_cost"].get<double>(), optimum, 1e-9 * std::max(1.0, optimum));
  }
}

TEST(ComicCommand, FloorMapOnOffAutoAndItsPlace) {
  // The shipped example walks a curve: by default its pages have a floor
  // map, the header band grows to the map's height and the rows start below
  // it; off puts the rows back under the layout's own header.
  const auto first_row_y = [](const json& plan) {
    return plan["pages"][0]["rows"][0]["y"].get<double>();
  };
  const double with_map = first_row_y(plan_of(kExample, {}));
  const double without = first_row_y(plan_of(kExample, {"--floor-map", "off"}));
  EXPECT_NEAR(with_map - without, (30 - 9) * 72 / 25.4,
              1e-6);  // a4-storyboard: 30 mm map, 9 mm header
  EXPECT_DOUBLE_EQ(first_row_y(plan_of(kExample, {"--floor-map", "on"})), with_map);
  // A layout without a place for one: on is bad usage naming the option.
  const auto strip = run_dyncomic(
      {"comic", kExample, "--layout", "figure-strip", "--floor-map", "on", "--plan", "-"});
  EXPECT_EQ(strip.exit_code, 2);
  EXPECT_NE(
      strip.err.find("--floor-map on: the layout 'figure-strip' has no place for a floor map"),
      std::string::npos)
      << strip.err;
  EXPECT_EQ(run_dyncomic({"comic", kExample, "--floor-map", "maybe", "--plan", "-"}).exit_code, 2);
}

TEST(ComicCommand, TimebarIsOneRowAsLongAsTheBar) {
  const json strip = plan_of(kExample, {"--timebar", "180mm"});
  EXPECT_EQ(strip["mode"], "timebar");
  expect_valid_plan(strip, 780);
  ASSERT_EQ(strip["pages"].size(), 1u);
  ASSERT_EQ(strip["pages"][0]["rows"].size(), 1u);
  const double bar = 180 * kPointsPerMillimetre;
  EXPECT_EQ(strip["pages"][0]["rows"][0]["width"], bar);
  // Without --page the page is a strip just big enough for the bar, with
  // the layout's margins, header, one row of panels over the time axis
  // band (in place of the captions), footer.
  const Layout layout = load_layout(kDefaultLayout, testing::project_data_dirs());
  const PageGeometry& page = layout.geometry;
  EXPECT_NEAR(strip["page"]["width"].get<double>(), bar + page.margin_left + page.margin_right,
              1e-9);
  EXPECT_NEAR(strip["page"]["height"].get<double>(),
              page.margin_top + page.header_height + page.panel_height + time_axis_band_height() +
                  page.footer_height + page.margin_bottom,
              1e-9);
  // A shorter bar shows fewer panels (§6.2, Figure 4), still every frame.
  const json short_strip = plan_of(kExample, {"--timebar", "2in"});
  EXPECT_LT(expect_valid_plan(short_strip, 780), expect_valid_plan(strip, 780));
  // On a given page the bar must fit inside the margins.
  const json on_a4 = plan_of(kExample, {"--timebar", "150mm", "--page", "A4"});
  EXPECT_NEAR(on_a4["page"]["width"].get<double>(), 595.27559055118104, 1e-9);
  EXPECT_EQ(on_a4["pages"][0]["rows"][0]["width"], 150 * kPointsPerMillimetre);
  const auto too_long =
      run_dyncomic({"comic", kExample, "--plan", "-", "--timebar", "200mm", "--page", "A4"});
  EXPECT_EQ(too_long.exit_code, 2);
  EXPECT_EQ(too_long.err,
            "dyncomic: --timebar 200mm: the time bar is longer than the page is wide inside its "
            "margins (527.244 pt)\n");
}

TEST(ComicCommand, PageSizesTakeUnitsAndNames) {
  const struct {
    const char* page;
    double width, height;
  } cases[] = {{"8.5inx11in", 612, 792},
               {"Letter", 612, 792},
               {"612ptx792pt", 612, 792},
               {"210mmx297mm", 595.27559055118104, 841.88976377952759},
               {"A4-landscape", 841.88976377952759, 595.27559055118104},
               {"29.7cmx42cm", 841.88976377952759, 1190.5511811023621}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.page);
    const json plan = plan_of(kExample, {"--page", c.page});
    EXPECT_NEAR(plan["page"]["width"].get<double>(), c.width, 1e-9);
    EXPECT_NEAR(plan["page"]["height"].get<double>(), c.height, 1e-9);
    // --page changes the size only: margins and gutters stay the layout's.
    const PageGeometry page = load_layout(kDefaultLayout, testing::project_data_dirs()).geometry;
    EXPECT_EQ(plan["page"]["margins"], (std::vector<double>{page.margin_top, page.margin_right,
                                                            page.margin_bottom, page.margin_left}));
    EXPECT_EQ(plan["page"]["gutter"], page.gutter);
    expect_valid_plan(plan, 780);
  }
}

TEST(ComicCommand, FramesAndUpAxisSelectTheMotion) {
  // Frames count from the selection's first frame.
  const json plan = plan_of(kExample, {"--frames", "100:399", "--fit"});
  expect_valid_plan(plan, 300);
}

// A z-up motion read as z-up plans like its y-up source.
TEST(ComicCommand, AZUpMotionReadAsZUpPlansLikeItsSource) {
  DYNCOMIC_REQUIRE_SHARED_DATA();
  const json zup = plan_of(real_motion("zup/131_02_zup.bvh"), {"--up", "z", "--fit"});
  const json yup = plan_of(real_motion("cmu-131/131_02.bvh"), {"--fit"});
  EXPECT_EQ(zup["pages"][0]["rows"].size(), yup["pages"][0]["rows"].size());
}

TEST(ComicCommand, WritesTheSameBytesEveryTime) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "dyncomic-compose-cli";
  std::filesystem::create_directories(dir);
  const auto read = [](const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  };
  const auto first =
      run_dyncomic({"comic", kExample, "--fit", "--plan", (dir / "a.json").string()});
  const auto second =
      run_dyncomic({"comic", kExample, "--fit", "--plan", (dir / "b.json").string()});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(first.out, "");
  EXPECT_EQ(read(dir / "a.json"), read(dir / "b.json"));
  EXPECT_EQ(read(dir / "a.json"), run_dyncomic({"comic", kExample, "--fit", "--plan", "-"}).out);
  std::filesystem::remove_all(dir);
}

TEST(ComicCommand, BadUsageExitsTwoAndWritesNothing) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "dyncomic-no-plan.json";
  std::filesystem::remove(out);
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"--panels", "0"}, "dyncomic: --panels 0: a comic has 1 panel or more\n"},
      {{"--threshold", "inf"},
       "dyncomic: --threshold inf: the complexity threshold must be a finite number\n"},
      {{"--timebar", "12qq"},
       "dyncomic: --timebar: '12qq' is no length (expected a number with a unit: mm, cm, in, pt, "
       "px, such as 210mm or 8.5in)\n"},
      {{"--timebar", "0mm"}, "dyncomic: --timebar 0mm: the time bar must be longer than 0\n"},
      {{"--page", "210x297"},
       "dyncomic: --page: '210x297': the width '210' is no length (expected a number with a unit: "
       "mm, cm, in, pt, px, such as 210mmx297mm)\n"},
      {{"--page", "A9"},
       "dyncomic: --page: 'A9' is no page size (expected WIDTHxHEIGHT with units, such as "
       "210mmx297mm, or a name: A3, A4, A5, A6, B4, B5, Letter, Legal, Tabloid, Comic, optionally "
       "-landscape)\n"},
      {{"--page", "100mmx40mm"},
       "dyncomic: --page 100mmx40mm: a page 113.386 pt high leaves 5.66929 pt inside its margins, "
       "header and footer: less than one row of panel and caption (134.646 pt)\n"},
      {{"--fit", "--panels", "3"}, "--panels excludes --fit"},
      {{"--threshold", "abc"}, "--threshold"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args[0] + " " + c.args[1]);
    std::vector<std::string> command = {"comic", kExample, "--plan", out.string()};
    command.insert(command.end(), c.args.begin(), c.args.end());
    const auto result = run_dyncomic(command);
    EXPECT_EQ(result.exit_code, 2);
    if (c.message.back() == '\n') {
      EXPECT_EQ(result.err, c.message);
    } else {
      EXPECT_NE(result.err.find(c.message), std::string::npos) << result.err;
    }
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  const auto no_plan = run_dyncomic({"comic", kExample, "--fit"});
  EXPECT_EQ(no_plan.exit_code, 2);
  EXPECT_EQ(no_plan.err,
            "dyncomic: nothing to write: give -o OUT (.pdf, .svg or .png) and/or --plan FILE\n");
}

TEST(ComicCommand, BadInputExitsOneAndWritesNothing) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "dyncomic-bad-input.json";
  std::filesystem::remove(out);
  const auto missing = run_dyncomic({"comic", "/nonexistent/walk.bvh", "--plan", out.string()});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err, "/nonexistent/walk.bvh: cannot open the motion file\n");
  // A motion cut short on standard input: the reader's located message.
  const auto cut = run_dyncomic({"comic", "-", "--plan", out.string()},
                                "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n");
  EXPECT_EQ(cut.exit_code, 1);
  EXPECT_EQ(cut.err.rfind("-:", 0), 0u) << cut.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace dyncomic

namespace dyncomic {
namespace {

// The frame ranges of a plan's panels, in reading order, as --cut reads them.
std::string plan_cut(const json& plan) {
  std::string cut;
  for (const json& page : plan["pages"])
    for (const json& row : page["rows"])
      for (const json& panel : row["panels"])
        cut += (cut.empty() ? "" : ",") + std::to_string(panel["first"].get<int>()) + "-" +
               std::to_string(panel["last"].get<int>());
  return cut;
}

TEST(ComicCommand, CutPrintsThePanelsOfItsFrameRanges) {
  const int leaves = leaf_count(kExample);
  for (int k = 1; k <= leaves; ++k) {
    SCOPED_TRACE(k);
    json by_count = plan_of(kExample, {"--panels", std::to_string(k)});
    json by_cut = plan_of(kExample, {"--cut", plan_cut(by_count)});
    EXPECT_EQ(by_cut["mode"], "cut");
    by_cut["mode"] = by_count["mode"];
    EXPECT_EQ(by_cut, by_count);
  }
  // The same from a plan file, comments and line breaks allowed.
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "dyncomic_cut_test_plan.txt";
  const json two = plan_of(kExample, {"--panels", "2"});
  std::ofstream(file) << "# walk_and_wave.bvh\n" << plan_cut(two) << "\n";
  json from_file = plan_of(kExample, {"--cut", "@" + file.string()});
  from_file["mode"] = two["mode"];
  EXPECT_EQ(from_file, two);
  // A mistake in the file is bad input at its line.
  std::ofstream(file) << "# walk_and_wave.bvh\n0-x\n";
  const auto bad_file =
      run_dyncomic({"comic", kExample, "--plan", "-", "--cut", "@" + file.string()});
  EXPECT_EQ(bad_file.exit_code, 1);
  EXPECT_NE(bad_file.err.find(file.string() + ":2:3: expected a frame number"), std::string::npos)
      << bad_file.err;
  std::filesystem::remove(file);
}

TEST(ComicCommand, CutOfRangesThatAreNoNodesIsBadUsageNamingTheNearest) {
  const auto result = run_dyncomic({"comic", kExample, "--plan", "-", "--cut", "0-100,101-779"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("dyncomic: --cut 0-100,101-779: frames 0-100 are not a node of the "
                            "motion's snapshot tree; the nearest nodes are "),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.out, "");
  const auto malformed = run_dyncomic({"comic", kExample, "--plan", "-", "--cut", "0-100;"});
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_NE(malformed.err.find("--cut 0-100;: expected ','"), std::string::npos) << malformed.err;
  EXPECT_EQ(
      run_dyncomic({"comic", kExample, "--plan", "-", "--cut", "0-779", "--panels", "2"}).exit_code,
      2);
}

}  // namespace
}  // namespace dyncomic
