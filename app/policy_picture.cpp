#include "app/policy_picture.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <set>
#include <utility>

#include "app/policy_agendas.h"
#include "app/process.h"
#include "experiments/file_io.h"
#include "render/kind_colors.h"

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

/// An edge in the human's terms: the human actions its observation reports ended, else what the
/// robot saw, else nothing (the literals themselves are only the edge's tooltip).
std::string headline(const planner::PolicyNode& from, const planner::PolicyEdge& e, const planner::Space& space) {
  std::string out;
  for (const std::string& who : e.observed) out += (out.empty() ? "" : ", ") + who + " ended";
  const planner::ObservationSequence seq = space.observations(e.obs);
  if (!seq.empty() && !seq.back().empty()) out += (out.empty() ? "" : ", ") + action_name(from, space) + " saw";
  if (out.empty()) out = "nothing observed";
  // An uncertain robot duration (D3): the branches also say when the robot's action ended.
  for (const planner::PolicyEdge& other : from.edges)
    if (other.end != e.end) return out + ", ended at t=" + std::to_string(e.end);
  return out;
}

/// Fill and text colour of a node of action kind `kind`: the kind's colour in the timeline too.
std::string kind_style(const std::string& kind) {
  const render::Color c = render::kind_color(kind);
  return "fillcolor=\"" + render::hex_color(c) + "\", fontcolor=\"" + (render::is_dark(c) ? "#ffffff" : "#1e2329") + "\"";
}

// Terminals are small: they end a path, they are not steps of it (the time goes beside them).
constexpr const char* kSuccess = "shape=doublecircle, fixedsize=true, width=0.22, height=0.22, fillcolor=\"#5cb85c\"";
constexpr const char* kFailure = "shape=octagon, fixedsize=true, width=0.3, height=0.3, fillcolor=\"#e06666\"";

// Figure 8 of the paper draws the path taken darker; the rest stays readable but recedes.
constexpr const char* kExecuted = "class=\"executed\", penwidth=3, color=\"#202020\"";
constexpr const char* kFadedNode = "class=\"faded\", color=\"#b0b0b0\", fontcolor=\"#909090\", fillcolor=\"#f2f2f2\"";
constexpr const char* kFadedEdge = "class=\"faded\", color=\"#c0c0c0\", fontcolor=\"#a0a0a0\"";

}  // namespace

std::string policy_dot(const planner::Policy& policy, const planner::Search& search, const PictureOptions& options) {
  using planner::PolicyEdge;
  using planner::PolicyNode;
  const planner::Space& space = search.space();
  // An action's kind is its schema name (`robot-clean(r1)` -> `robot-clean`), coloured by
  // render::kind_color() as the timeline colours it; the legend lists the kinds in order of use.
  std::vector<std::string> kinds;
  auto kind_of = [&](const std::string& name) {
    const std::string kind = name.substr(0, name.find('('));
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) kinds.push_back(kind);
    return kind;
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
  if (count == 0)  // a dead-end start (D6): one box saying so, with the agendas below as always
    out += "  nopolicy [shape=octagon, fillcolor=\"#e06666\", label=\"" + dot_string(planner::no_policy_text(space)) +
           "\"];\n";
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
    const std::string t = std::to_string(space.robot_time(n.belief));
    out += "  n" + std::to_string(n.id) + " [";
    if (n.terminal()) {
      // No text inside: the outcome and time go beside the small shape, and into its tooltip.
      out += std::string(n.success() ? kSuccess : kFailure) + ", label=\"\", xlabel=<<FONT POINT-SIZE=\"9\">" +
             (n.success() ? "" : "failure ") + "t=" + t + "</FONT>>, tooltip=\"" + name + " t=" + t + " v=" +
             fixed3(n.value) + "\"";
    } else {
      std::string label = dot_string(name) + (repeats > 1 ? " x" + std::to_string(repeats) : "") + "\\nt=" + t;
      if (repeats > 1) label += ".." + std::to_string(space.robot_time(tail->belief));
      label += " v=" + fixed3(n.value);
      out += "label=\"" + label + "\", " + kind_style(kind_of(name));
    }
    if (run) out += std::string(", ") + (executed ? kExecuted : kFadedNode);
    out += "];\n";
    for (const PolicyEdge& e : tail->edges) {
      const bool branch = tail->edges.size() > 1;
      const std::string literals = space.observation_text(e.obs);
      std::string attrs;
      if (branch) {
        // A padded table: the labels of two branches between the same nodes would touch.
        attrs = "label=<<TABLE BORDER=\"0\" CELLPADDING=\"1\" CELLSPACING=\"0\"><TR><TD CELLPADDING=\"1\">" +
                dot_html(headline(*tail, e, space)) + "</TD><TD WIDTH=\"10\"></TD></TR><TR><TD>p=" + fixed3(e.probability) +
                "</TD><TD></TD></TR></TABLE>>";
      } else if (literals != "[]") {  // a lone edge: what was seen, in small print
        attrs = "label=<<FONT POINT-SIZE=\"8\">" + dot_html(headline(*tail, e, space)) + "</FONT>>, fontcolor=\"#6b7480\"";
      } else {
        attrs = "label=\"\"";  // nothing observed on a lone edge: nothing to say
      }
      if (literals != "[]") attrs += ", tooltip=\"" + dot_string(literals) + "\", labeltooltip=\"" + dot_string(literals) + "\"";
      if (branch) attrs += ", color=\"#3060a0\", fontcolor=\"#3060a0\", penwidth=1.5";
      if (run) attrs += std::string(", ") + (taken.count({tail->id, e.target}) ? kExecuted : kFadedEdge);
      out += "  n" + std::to_string(n.id) + " -> n" + std::to_string(e.target) + " [" + attrs + "];\n";
    }
  }
  // A legend: one swatch per action kind, then the two terminal shapes.
  out += "  subgraph cluster_legend {\n    label=\"action kinds\"; fontname=\"DejaVu Sans\"; style=dashed;\n";
  for (std::size_t i = 0; i < kinds.size(); ++i)
    out += "    k" + std::to_string(i) + " [label=\"" + dot_string(kinds[i]) + "\", " + kind_style(kinds[i]) + "];\n";
  // Each terminal shape with its name in a plain node after it (an xlabel would land anywhere).
  out += std::string("    ksuccess [") + kSuccess + ", label=\"\"];\n    ksuccess_name [shape=plaintext, style=solid, label=\"success\"];\n" +
         "    kfailure [" + kFailure + ", label=\"\"];\n    kfailure_name [shape=plaintext, style=solid, label=\"failure\"];\n  }\n";
  // The agendas below the policy, as the lower half of Figure 8 shows them.
  out += "  subgraph agenda_row {\n    rank=sink;\n  " + agenda_panel_dot(space.problem()) + "  }\n}\n";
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
