#include "app/policy_picture.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <set>
#include <utility>

#include "app/process.h"
#include "experiments/file_io.h"

namespace cohabit::app {

namespace {

std::string fixed3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

/// `s` inside a quoted DOT string.
std::string dot_string(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

/// `s` inside a DOT HTML-like label.
std::string html(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

/// An edge in the human's terms: the human actions seen to end, else what the robot saw, else
/// nothing (the literals go underneath, in small print).
std::string headline(const planner::PolicyNode& from, const planner::PolicyEdge& e, const planner::Space& space) {
  std::string out;
  for (const std::string& who : e.observed) out += (out.empty() ? "" : ", ") + who + " ended";
  const planner::ObservationSequence seq = space.observations(e.obs);
  if (!seq.empty() && !seq.back().empty()) out += (out.empty() ? "" : ", ") + action_name(from, space) + " saw";
  return out.empty() ? "nothing observed" : out;
}

// Figure 8 of the paper draws the path taken darker; the rest stays readable but recedes.
constexpr const char* kExecuted = "class=\"executed\", penwidth=3, color=\"#202020\"";
constexpr const char* kFadedNode = "class=\"faded\", color=\"#b0b0b0\", fontcolor=\"#909090\", fillcolor=\"#f2f2f2\"";
constexpr const char* kFadedEdge = "class=\"faded\", color=\"#c0c0c0\", fontcolor=\"#a0a0a0\"";

}  // namespace

std::string policy_dot(const planner::Policy& policy, const planner::Search& search, const PictureOptions& options) {
  using planner::PolicyEdge;
  using planner::PolicyNode;
  const planner::Space& space = search.space();
  // An action's kind is its schema name (`robot-clean(r1)` -> `robot-clean`); each kind gets the
  // next colour of a fixed palette in the order kinds first appear, so a picture is reproducible.
  static constexpr const char* kPalette[] = {"#dbe9f6", "#fff2b3", "#e3dcf5", "#fde0c5", "#d7f0ee",
                                             "#f3d9e8", "#e8eccf", "#e0e0e0"};
  std::vector<std::string> kinds;
  auto kind_colour = [&](const std::string& name) {
    const std::string kind = name.substr(0, name.find('('));
    auto it = std::find(kinds.begin(), kinds.end(), kind);
    if (it == kinds.end()) it = kinds.insert(kinds.end(), kind);
    return kPalette[static_cast<std::size_t>(it - kinds.begin()) % std::size(kPalette)];
  };
  const bool run = !options.executed.empty();
  const std::set<std::int32_t> visited(options.executed.begin(), options.executed.end());
  std::set<std::pair<std::int32_t, std::int32_t>> taken;
  for (std::size_t i = 1; i < options.executed.size(); ++i) taken.emplace(options.executed[i - 1], options.executed[i]);

  std::string out =
      "digraph policy {\n  rankdir=TB;\n  node [shape=box, style=\"rounded,filled\", fontname=\"DejaVu Sans\"];\n"
      "  edge [fontname=\"DejaVu Sans\", fontsize=10];\n";
  // Runs of the same action joined by unobserved edges are drawn as one node (`robot-wait x12`),
  // as format_plan() prints them, so long waits do not stretch the picture.
  const std::size_t count = policy.nodes.size();
  std::vector<int> in_degree(count, 0);
  for (const PolicyNode& n : policy.nodes)
    for (const PolicyEdge& e : n.edges) ++in_degree[static_cast<std::size_t>(e.target)];
  auto next_in_run = [&](const PolicyNode& n) -> const PolicyNode* {
    if (n.terminal() || n.edges.size() != 1 || space.observation_text(n.edges[0].obs) != "[]") return nullptr;
    const PolicyNode& m = policy.nodes[static_cast<std::size_t>(n.edges[0].target)];
    if (m.terminal() || m.action != n.action || in_degree[static_cast<std::size_t>(m.id)] != 1) return nullptr;
    return &m;
  };
  std::vector<bool> absorbed(count, false);
  for (const PolicyNode& n : policy.nodes)
    if (const PolicyNode* m = next_in_run(n)) absorbed[static_cast<std::size_t>(m->id)] = true;
  for (const PolicyNode& n : policy.nodes) {
    if (absorbed[static_cast<std::size_t>(n.id)]) continue;
    const PolicyNode* tail = &n;
    int repeats = 1;
    bool executed = visited.count(n.id) > 0;
    while (const PolicyNode* m = next_in_run(*tail)) {
      tail = m;
      ++repeats;
      executed = executed || visited.count(m->id) > 0;
    }
    const std::string name = action_name(n, space);
    std::string label = dot_string(name) + (repeats > 1 ? " x" + std::to_string(repeats) : "") +
                        "\\nt=" + std::to_string(space.robot_time(n.belief));
    if (repeats > 1) label += ".." + std::to_string(space.robot_time(tail->belief));
    label += " v=" + fixed3(n.value);
    out += "  n" + std::to_string(n.id) + " [label=\"" + label + "\", ";
    if (n.terminal())
      out += n.success() ? "shape=doublecircle, fillcolor=\"#9fdf9f\"" : "shape=octagon, fillcolor=\"#f4a3a3\"";
    else
      out += std::string("fillcolor=\"") + kind_colour(name) + "\"";
    if (run) out += std::string(", ") + (executed ? kExecuted : kFadedNode);
    out += "];\n";
    for (const PolicyEdge& e : tail->edges) {
      const bool branch = tail->edges.size() > 1;
      const std::string literals = space.observation_text(e.obs);
      std::string attrs;
      if (branch || literals != "[]") {  // nothing observed on a lone edge: nothing to say
        attrs = "label=<" + html(headline(*tail, e, space)) + (branch ? ", p=" + fixed3(e.probability) : "") +
                "<BR/><FONT POINT-SIZE=\"8\">" + html(literals) + "</FONT>>";
      } else {
        attrs = "label=\"\"";
      }
      if (branch) attrs += ", color=\"#3060a0\", fontcolor=\"#3060a0\", penwidth=1.5";
      if (run) attrs += std::string(", ") + (taken.count({tail->id, e.target}) ? kExecuted : kFadedEdge);
      out += "  n" + std::to_string(n.id) + " -> n" + std::to_string(e.target) + " [" + attrs + "];\n";
    }
  }
  // A legend: one swatch per action kind, then the two terminal shapes.
  out += "  subgraph cluster_legend {\n    label=\"action kinds\"; fontname=\"DejaVu Sans\"; style=dashed;\n";
  for (std::size_t i = 0; i < kinds.size(); ++i)
    out += "    k" + std::to_string(i) + " [label=\"" + dot_string(kinds[i]) + "\", fillcolor=\"" +
           kPalette[i % std::size(kPalette)] + "\"];\n";
  out += "    ksuccess [label=\"success\", shape=doublecircle, fillcolor=\"#9fdf9f\"];\n"
         "    kfailure [label=\"failure\", shape=octagon, fillcolor=\"#f4a3a3\"];\n  }\n}\n";
  return out;
}

PictureResult write_policy_picture(const std::string& dot_text, const std::string& path, const std::string& format) {
  PictureResult r;
  const auto dot = find_on_path("dot");
  if (!dot) {
    r.fallback = true;
    r.written = std::filesystem::path(path).replace_extension(".dot").string();
    r.ok = experiments::write_file_atomically(r.written, dot_text);
    r.message = r.ok ? "Graphviz `dot` is not installed (Debian package graphviz), so no " + format +
                           " was made; wrote the DOT file " + r.written + " instead"
                     : r.written + ": error: cannot write the policy";
    return r;
  }
  const std::string tmp = path + ".tmp";
  const ProcessResult run = run_process({*dot, "-T" + format, "-o", tmp}, dot_text);
  std::error_code ec;
  if (!run.ok()) {
    std::filesystem::remove(tmp, ec);
    r.message = path + ": error: Graphviz dot failed (exit " + std::to_string(run.exit_code) + ")" +
                (run.error_text.empty() ? "" : ": " + run.error_text);
    while (!r.message.empty() && r.message.back() == '\n') r.message.pop_back();
    return r;
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    r.message = path + ": error: cannot write the picture";
    return r;
  }
  r.ok = true;
  r.written = path;
  return r;
}

PictureResult write_policy_svg(const planner::Policy& policy, const planner::Search& search,
                               const PictureOptions& options, const std::string& path) {
  return write_policy_picture(policy_dot(policy, search, options), path, "svg");
}

}  // namespace cohabit::app
