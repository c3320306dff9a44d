// `cohabit plan --svg/--png`: the policy laid out by Graphviz, and the DOT fallback without it;
// app/policy_picture.h's executed path: exactly the visited nodes and the edges between them drawn
// dark (SVG class `executed`), the rest faded.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "app/loader/yaml_loader.h"
#include "app/policy_picture.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

namespace fs = std::filesystem;
using testing::run_cohabit;

bool dot_installed() { return std::system("command -v dot >/dev/null 2>&1") == 0; }

std::string read(const fs::path& p) { return testing::slurp(p.string()); }

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = testing::fresh_dir("picture", name);
  fs::create_directories(dir);
  return dir;
}

TEST(PolicyPicture, SvgShowsTheBranchAndTheTerminals) {
  if (!dot_installed()) GTEST_SKIP() << "Graphviz `dot` is not installed (Debian package graphviz)";
  const fs::path dir = fresh_dir("svg");
  const auto r = run_cohabit("plan scenarios/vacuum/example.yaml --svg " + (dir / "p.svg").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string svg = read(dir / "p.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  // The vacuum example branches on where the human is: the edge labels carry the observations.
  // (Graphviz writes '-' as "&#45;" in SVG text.)
  EXPECT_NE(svg.find("human&#45;in = livingroom]"), std::string::npos) << svg.substr(0, 2000);
  // ... under the same in the human's terms.
  EXPECT_NE(svg.find("go(livingroom) ended, p=0.600"), std::string::npos) << svg.substr(0, 2000);
  EXPECT_NE(svg.find("success"), std::string::npos);
  EXPECT_NE(svg.find("action kinds"), std::string::npos);  // the legend
  EXPECT_FALSE(fs::exists(dir / "p.svg.tmp"));
}

TEST(PolicyPicture, PngIsAPng) {
  if (!dot_installed()) GTEST_SKIP() << "Graphviz `dot` is not installed (Debian package graphviz)";
  const fs::path dir = fresh_dir("png");
  const auto r = run_cohabit("plan scenarios/moving-table/example.yaml --png " + (dir / "p.png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string png = read(dir / "p.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST(PolicyPicture, WithoutGraphvizTheDotFileIsWrittenInstead) {
  const fs::path dir = fresh_dir("fallback");
  // An empty PATH: `dot` cannot be found (the binary itself is run by its full path).
  const auto r = run_cohabit("plan scenarios/vacuum/example.yaml --svg " + (dir / "p.svg").string(),
                             "PATH=" + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("Graphviz `dot` is not installed"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "p.svg"));
  const std::string dot = read(dir / "p.dot");
  EXPECT_EQ(dot.rfind("digraph policy {", 0), 0u);
}

TEST(PolicyPicture, UnwritablePathIsBadInput) {
  if (!dot_installed()) GTEST_SKIP() << "Graphviz `dot` is not installed (Debian package graphviz)";
  const auto r = run_cohabit("plan scenarios/vacuum/example.yaml --svg /nonexistent-dir/p.svg");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent-dir/p.svg"), std::string::npos) << r.output;
}

/// The `<title>` of every SVG group of `kind` ("node" or "edge"), mapped to its extra class.
std::map<std::string, std::string> svg_groups(const std::string& svg, const std::string& kind) {
  std::map<std::string, std::string> out;
  const std::string marker = "class=\"" + kind;
  for (std::size_t at = svg.find(marker); at != std::string::npos; at = svg.find(marker, at + 1)) {
    const std::size_t cls = at + marker.size();
    const std::size_t quote = svg.find('"', cls);
    const std::size_t title = svg.find("<title>", quote) + 7;
    out[svg.substr(title, svg.find("</title>", title) - title)] = svg.substr(cls, quote - cls);
  }
  return out;
}

TEST(PolicyPicture, ARunsExecutedPathIsDrawnDarkAndNothingElse) {
  if (!dot_installed()) GTEST_SKIP() << "Graphviz `dot` is not installed (Debian package graphviz)";
  planner::Diagnostics diags;
  const auto problem = load_grounded_problem(std::string(COHABIT_SOURCE_DIR) + "/scenarios/vacuum/example.yaml", diags);
  ASSERT_TRUE(problem) << diags.format();
  planner::Search search(*problem, planner::SearchOptions{});
  search.solve();
  const planner::Policy policy = planner::extract_policy(search);
  // A run that takes the last branch everywhere, down to a terminal.
  PictureOptions options;
  for (std::int32_t id = 0;;) {
    options.executed.push_back(id);
    const planner::PolicyNode& n = policy.nodes[static_cast<std::size_t>(id)];
    if (n.terminal()) break;
    id = n.edges.back().target;
  }
  const std::set<std::int32_t> visited(options.executed.begin(), options.executed.end());
  ASSERT_GT(visited.size(), 2u);

  const fs::path dir = fresh_dir("executed");
  const PictureResult pic = write_policy_svg(policy, search, options, (dir / "run.svg").string());
  ASSERT_TRUE(pic.ok) << pic.message;
  const std::string svg = read(dir / "run.svg");

  // Every drawn policy node (`n<id>`; a run of waits is drawn once, as its first node) is marked
  // executed exactly when the run visited it, and the legend (`k...`) is left alone.
  std::size_t dark = 0;
  for (const auto& [title, cls] : svg_groups(svg, "node")) {
    if (title.rfind("n", 0) != 0) {
      EXPECT_EQ(cls, "") << title;
      continue;
    }
    const bool was_visited = visited.count(std::stoi(title.substr(1))) > 0;
    EXPECT_EQ(cls, was_visited ? " executed" : " faded") << title;
    dark += was_visited;
  }
  EXPECT_GE(dark, 2u);
  // Edges: dark exactly from one visited node to the next (Graphviz writes `->` as `&#45;&gt;`).
  std::size_t dark_edges = 0;
  for (const auto& [title, cls] : svg_groups(svg, "edge")) {
    const std::size_t arrow = title.find("&#45;&gt;");
    ASSERT_NE(arrow, std::string::npos) << title;
    const int to = std::stoi(title.substr(arrow + 10));
    const bool from_visited = visited.count(std::stoi(title.substr(1, arrow - 1))) > 0;
    EXPECT_EQ(cls, from_visited && visited.count(to) ? " executed" : " faded") << title;
    dark_edges += cls == " executed";
  }
  EXPECT_EQ(dark_edges, dark - 1);  // a path: one edge into every dark node but the first
  EXPECT_NE(svg.find("stroke-width=\"3\""), std::string::npos);  // penwidth=3
}

TEST(PolicyPicture, WithoutARunNothingIsMarked) {
  planner::Diagnostics diags;
  const auto problem = load_grounded_problem(std::string(COHABIT_SOURCE_DIR) + "/scenarios/vacuum/example.yaml", diags);
  ASSERT_TRUE(problem) << diags.format();
  planner::Search search(*problem, planner::SearchOptions{});
  search.solve();
  const std::string dot = policy_dot(planner::extract_policy(search), search);
  EXPECT_EQ(dot.find("executed"), std::string::npos);
  EXPECT_EQ(dot.find("faded"), std::string::npos);
  EXPECT_NE(dot.find("go(livingroom) ended, p=0.600"), std::string::npos) << dot;
}

}  // namespace
}  // namespace cohabit::app
