// `dyncomic explore MOTION -o PAGE.html` run the way a user runs it: the
// page's embedded data, its first view, the print command, and its errors.
// (The page in a browser: tests/browser/.)
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/shared_data.h"

namespace dyncomic {
namespace {

using nlohmann::json;
using testing::run_dyncomic;

const std::string kExample = testing::example_motion().string();

// The data a page embeds, read back from its HTML.
json page_data(const std::string& html) {
  const std::string open = "<script id=\"dyncomic-data\" type=\"application/json\">";
  const std::size_t from = html.find(open);
  if (from == std::string::npos) return json();
  const std::size_t to = html.find("</script>", from);
  return json::parse(html.substr(from + open.size(), to - from - open.size()));
}

TEST(ExploreCommand, WritesOnePageHoldingTheTreeAndTheCommandThatPrintsIt) {
  const auto page = run_dyncomic({"explore", kExample, "-o", "-", "--panels", "4", "--frames",
                                  "0:400", "--template", "paper"});
  ASSERT_EQ(page.exit_code, 0) << page.err;
  EXPECT_EQ(page.out.rfind("<!DOCTYPE html>", 0), 0u);
  const json data = page_data(page.out);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["first_view"].size(), 4u);
  EXPECT_EQ(data["frame_count"], 401);
  EXPECT_EQ(data["look"]["name"], "paper");
  EXPECT_EQ(data["print"], "dyncomic comic " + kExample + " --frames 0:400 --template paper");
  // The tree is the one `tree --json` writes.
  const auto tree = run_dyncomic({"tree", kExample, "--frames", "0:400", "--json", "-"});
  ASSERT_EQ(tree.exit_code, 0) << tree.err;
  const json nodes = json::parse(tree.out)["nodes"];
  ASSERT_EQ(data["nodes"].size(), nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    EXPECT_EQ(data["nodes"][i]["f"], nodes[i]["first"]);
    EXPECT_EQ(data["nodes"][i]["l"], nodes[i]["last"]);
  }
  // The same input gives the same bytes.
  EXPECT_EQ(run_dyncomic({"explore", kExample, "-o", "-", "--panels", "4", "--frames", "0:400",
                          "--template", "paper"})
                .out,
            page.out);
}

TEST(ExploreCommand, QuotesWordsOfThePrintCommandForTheShell) {
  const auto page = run_dyncomic({"explore", kExample, "-o", "-", "--title", "Walk 'n' wave"});
  ASSERT_EQ(page.exit_code, 0) << page.err;
  EXPECT_EQ(page_data(page.out)["print"],
            "dyncomic comic " + kExample + " --title 'Walk '\\''n'\\'' wave'");
}

TEST(ExploreCommand, BadRequestsAreBadUsage) {
  const auto zero = run_dyncomic({"explore", kExample, "-o", "-", "--panels", "0"});
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_NE(zero.err.find("--panels 0: a comic has 1 panel or more"), std::string::npos)
      << zero.err;
  const auto many = run_dyncomic({"explore", kExample, "-o", "-", "--panels", "999"});
  EXPECT_EQ(many.exit_code, 2);
  EXPECT_NE(many.err.find("--panels 999"), std::string::npos) << many.err;
  EXPECT_EQ(run_dyncomic({"explore", kExample}).exit_code, 2);  // no -o
  EXPECT_EQ(
      run_dyncomic({"explore", kExample, "-o", "-", "--panels", "2", "--threshold", "1"}).exit_code,
      2);
  // Never over its own input.
  const auto over = run_dyncomic({"explore", kExample, "-o", kExample});
  EXPECT_EQ(over.exit_code, 2);
  EXPECT_EQ(over.out, "");
}

}  // namespace
}  // namespace dyncomic
