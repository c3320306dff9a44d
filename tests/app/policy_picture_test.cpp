// `cohabit plan --svg/--png`: the policy laid out by Graphviz (branches named by the human action
// observed, small success nodes, the agendas below, kinds in their timeline colours), and the DOT
// fallback without it;
// app/policy_picture.h's executed path: exactly the visited nodes and the edges between them drawn
// dark (SVG class `executed`), the rest faded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/loader/yaml_loader.h"
#include "app/policy_agendas.h"
#include "app/policy_picture.h"
#include "app/run_timeline.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "render/kind_colors.h"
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
  // The vacuum example branches on where the human went: the branches are labelled with the
  // human action whose end the observation reports, and their probability.
  EXPECT_NE(svg.find(">go(livingroom) ended</text>"), std::string::npos) << svg.substr(0, 2000);
  EXPECT_NE(svg.find(">go(bedroom) ended</text>"), std::string::npos);
  EXPECT_NE(svg.find(">p=0.600</text>"), std::string::npos);
  EXPECT_NE(svg.find(">p=0.400</text>"), std::string::npos);
  // The literals are no text of the picture, only the edges' tooltips. (Graphviz writes '-' as
  // "&#45;" in SVG text.)
  EXPECT_EQ(svg.find(">[human&#45;in"), std::string::npos);
  EXPECT_NE(svg.find("xlink:title=\"[human&#45;in = livingroom] []\""), std::string::npos);
  EXPECT_NE(svg.find("success t=66"), std::string::npos);  // a success node's tooltip
  EXPECT_NE(svg.find("action kinds"), std::string::npos);  // the legend
  EXPECT_NE(svg.find("agendas of the human"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "p.svg.tmp"));
}

/// The numbers of attribute `name` in the SVG group whose `<title>` is `title`.
std::vector<double> group_numbers(const std::string& svg, const std::string& title, const std::string& name) {
  std::vector<double> out;
  const std::size_t at = svg.find("<title>" + title + "</title>");
  if (at == std::string::npos) return out;
  // Graphviz writes a comment before each group: the group ends where the next one begins.
  const std::size_t end = std::min(svg.find("<!--", at), svg.size());
  for (std::size_t p = svg.find(" " + name + "=\"", at); p < end; p = svg.find(" " + name + "=\"", p + 1))
    out.push_back(std::stod(svg.substr(p + name.size() + 3)));
  return out;
}

TEST(PolicyPicture, SuccessNodesAreSmallAndAgendasSitBelowThePolicy) {
  if (!dot_installed()) GTEST_SKIP() << "Graphviz `dot` is not installed (Debian package graphviz)";
  const fs::path dir = fresh_dir("small-success");
  const auto r = run_cohabit("plan scenarios/vacuum/example.yaml --svg " + (dir / "p.svg").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string svg = read(dir / "p.svg");
  // n38 is the success at t=66 (cohabit plan prints it as `38: success`): two rings of at most
  // 12 points; a step's box (n0) is far wider.
  const std::vector<double> rings = group_numbers(svg, "n38", "rx");
  ASSERT_EQ(rings.size(), 2u) << svg.substr(svg.find("<title>n38"), 400);
  for (const double rx : rings) EXPECT_LE(rx, 12.0);
  ASSERT_NE(svg.find("<title>n0</title>"), std::string::npos);
  // The agendas: every box of theirs is lower (a larger y) than every policy node.
  const std::vector<double> success_y = group_numbers(svg, "n38", "cy");
  const std::vector<double> panel_y = group_numbers(svg, "agendas", "y");
  ASSERT_FALSE(success_y.empty());
  ASSERT_FALSE(panel_y.empty());
  EXPECT_GT(*std::min_element(panel_y.begin(), panel_y.end()), success_y.front());
}

TEST(PolicyPicture, AgendasAreRowsOfTheirActionsWithDurations) {
  planner::Diagnostics diags;
  const auto problem = load_grounded_problem(std::string(COHABIT_SOURCE_DIR) + "/scenarios/vacuum/example.yaml", diags);
  ASSERT_TRUE(problem) << diags.format();
  const std::string panel = agenda_panel_dot(*problem);
  // A1: breakfast, go(livingroom), relax; A2: breakfast, go(bedroom), nap, go(livingroom), relax.
  const std::size_t a1 = panel.find("<B>A1</B> p=0.60"), a2 = panel.find("<B>A2</B> p=0.40");
  ASSERT_NE(a1, std::string::npos) << panel;
  ASSERT_NE(a2, std::string::npos) << panel;
  ASSERT_LT(a1, a2);
  const std::string row1 = panel.substr(a1, a2 - a1), row2 = panel.substr(a2);
  const auto order = [](const std::string& row, std::vector<std::string> texts) {
    std::size_t at = 0;
    for (const std::string& t : texts) {
      at = row.find(t, at);
      if (at == std::string::npos) return false;
    }
    return true;
  };
  EXPECT_TRUE(order(row1, {">breakfast<BR/>15 min<", ">to livingroom<BR/>1 min<", ">relax<BR/>50 min<"})) << row1;
  EXPECT_TRUE(order(row2, {">breakfast<", ">to bedroom<", ">nap<BR/>45 min<", ">to livingroom<", ">relax<"})) << row2;
  EXPECT_EQ(row1.find("nap"), std::string::npos);
  // Each activity in its timeline colour.
  EXPECT_NE(row1.find("BGCOLOR=\"" + render::hex_color(render::kind_color("relax")) + "\""), std::string::npos);
  EXPECT_NE(row1.find("BGCOLOR=\"" + render::hex_color(render::kind_color("walk")) + "\""), std::string::npos);
}

/// The fill colour of every DOT node whose label starts with `action` + "(".
std::set<std::string> fills_of(const std::string& dot, const std::string& action) {
  std::set<std::string> out;
  for (std::size_t at = dot.find("[label=\"" + action + "("); at != std::string::npos;
       at = dot.find("[label=\"" + action + "(", at + 1)) {
    const std::size_t f = dot.find("fillcolor=\"", at) + 11;
    out.insert(dot.substr(f, dot.find('"', f) - f));
  }
  return out;
}

TEST(PolicyPicture, AKindHasOneColourWhateverComesFirst) {
  // The vacuum policy starts with robot-move; the moving table's uses robot-stay and robot-sleep
  // first and robot-move third. By order of appearance they coloured robot-move differently.
  const auto dot_of = [](const std::string& file) {
    planner::Diagnostics diags;
    const auto problem = load_grounded_problem(std::string(COHABIT_SOURCE_DIR) + "/" + file, diags);
    EXPECT_TRUE(problem) << diags.format();
    planner::Search search(*problem, planner::SearchOptions{});
    search.solve();
    return policy_dot(planner::extract_policy(search), search);
  };
  const std::string vacuum = dot_of("scenarios/vacuum/example.yaml");
  const std::string table = dot_of("scenarios/moving-table/example.yaml");
  ASSERT_LT(table.find("robot-stay"), table.find("robot-move"));
  const std::set<std::string> expected = {render::hex_color(render::kind_color("robot-move"))};
  EXPECT_EQ(fills_of(vacuum, "robot-move"), expected);
  EXPECT_EQ(fills_of(table, "robot-move"), expected);
  // The timeline paints a robot-move bar with the very same colour (app/run_timeline.h's kind).
  EXPECT_EQ(render::kind_color(robot_action_kind("robot-move(kitchen)")), render::kind_color("robot-move"));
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
  EXPECT_NE(dot.find("go(livingroom) ended</TD>"), std::string::npos) << dot;
  EXPECT_NE(dot.find("p=0.600</TD>"), std::string::npos) << dot;
}

}  // namespace
}  // namespace cohabit::app
