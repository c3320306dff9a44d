// summary.md and the box plot of `cohabit bench` (experiments/bench.h): per-cell quartiles of CPU
// time and expansions for each search-control mode, the value and cost of domain knowledge against
// brute force in the paper's own terms, statuses, verification and totals; the plot is drawn by
// gnuplot (through the caller's ToolRunner) from a script and data files written next to it, like
// the paper's Figures 3-6.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "experiments/bench.h"
#include "experiments/file_io.h"

namespace cohabit::experiments {

namespace fs = std::filesystem;

namespace {

/// Linear-interpolation quantile (R type 7) of sorted `v`.
double quantile(const std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  const double h = static_cast<double>(v.size() - 1) * q;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= v.size()) return v.back();
  return v[lo] + (h - static_cast<double>(lo)) * (v[lo + 1] - v[lo]);
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

using Cell = std::pair<int, int>;  // agendas, events

/// The cells of `setup` in the paper's order.
std::vector<Cell> cells(const Setup& setup) {
  std::vector<Cell> c;
  for (const int a : setup.agendas)
    for (const int e : setup.events) c.emplace_back(a, e);
  return c;
}

/// `median [Q1, Q3] max` columns of `values` for one mode.
std::string quartile_columns(std::vector<double> values, const char* format) {
  if (values.empty()) return " - | - | - | - |";
  std::sort(values.begin(), values.end());
  return " " + fmt(format, quantile(values, 0.5)) + " | " + fmt(format, quantile(values, 0.25)) + " | " +
         fmt(format, quantile(values, 0.75)) + " | " + fmt(format, values.back()) + " |";
}

/// One table: a row per cell, the quartiles of `field` for each mode.
void quartile_table(std::ostringstream& md, const Setup& setup, const std::vector<RunRecord>& rows,
                    const std::vector<std::string>& modes, double (*field)(const RunRecord&), const char* format) {
  md << "| agendas | events | problems |";
  for (const auto& m : modes) md << ' ' << m << ": median | Q1 | Q3 | max |";
  md << "\n|---:|---:|---:|";
  for (std::size_t i = 0; i < modes.size(); ++i) md << "---:|---:|---:|---:|";
  md << '\n';
  for (const Cell& c : cells(setup)) {
    std::map<std::string, std::vector<double>> by_mode;
    std::size_t n = 0;
    for (const RunRecord& r : rows)
      if (r.agendas == c.first && r.events == c.second) by_mode[r.control].push_back(field(r));
    for (const auto& [m, v] : by_mode) n = std::max(n, v.size());
    if (n == 0) continue;
    md << "| " << c.first << " | " << c.second << " | " << n << " |";
    for (const auto& m : modes) md << quartile_columns(by_mode[m], format);
    md << '\n';
  }
  md << '\n';
}

/// The value and cost comparison of `domain` against `none`, in the paper's phrasing.
void comparison(std::ostringstream& md, const std::vector<RunRecord>& rows) {
  std::map<std::string, const RunRecord*> none;
  for (const RunRecord& r : rows)
    if (r.control == "none") none[r.file] = &r;
  std::size_t pairs = 0, losses = 0, above = 0, cost_up = 0, cost_down = 0;
  double max_loss = 0, max_rel_loss = 0, max_cost_up = 0;
  const RunRecord* worst_cost = nullptr;
  const RunRecord* worst_loss = nullptr;
  for (const RunRecord& d : rows) {
    if (d.control != "domain" || !none.count(d.file)) continue;
    const RunRecord& n = *none[d.file];
    ++pairs;
    constexpr double kEps = 1e-9;
    if (d.value < n.value - kEps) {
      ++losses;
      if (n.value - d.value > max_loss) worst_loss = &d;
      max_loss = std::max(max_loss, n.value - d.value);
      max_rel_loss = std::max(max_rel_loss, (n.value - d.value) / n.value);
    } else if (d.value > n.value + kEps) {
      ++above;
    } else if (d.cost > n.cost + kEps) {
      ++cost_up;
      const double rel = n.cost > kEps ? (d.cost - n.cost) / n.cost : INFINITY;
      if (!worst_cost || rel > max_cost_up) worst_cost = &d;
      max_cost_up = std::max(max_cost_up, rel);
    } else if (d.cost < n.cost - kEps) {
      ++cost_down;
    }
  }
  md << "## Domain knowledge against brute force\n\n";
  if (pairs == 0) {
    md << "Not both modes were run: nothing to compare.\n\n";
    return;
  }
  md << "Over the " << pairs << " problems solved in both modes:\n\n";
  if (losses == 0) {
    md << "- **Success degree**: the policies generated with domain knowledge solved every problem with the same "
          "success degree as the ones generated without.\n";
  } else {
    md << "- **Success degree**: the solutions of " << fmt("%.2f", 100.0 * static_cast<double>(losses) / static_cast<double>(pairs))
       << " % of the problems (" << losses << " out of " << pairs
       << ") using domain knowledge reported a loss in success degree of at most " << fmt("%.2f", 100 * max_loss)
       << " % (absolute, on the scale 0..1; at most " << fmt("%.2f", 100 * max_rel_loss)
       << " % of the exhaustive optimum; worst: `" << worst_loss->file << "`).\n";
  }
  if (cost_up == 0) {
    md << "- **Cost**: where the success degree is the same, the policies had the same costs";
    md << (cost_down > 0 ? " or lower (" + std::to_string(cost_down) + " problems: a bug, brute force is optimal)" : "")
       << ".\n";
  } else {
    md << "- **Cost**: in " << cost_up << " out of " << pairs - losses
       << " problems of the same success degree an increase in the cost has been observed. In the worst case, "
          "one of the problems with "
       << worst_cost->agendas << " human agendas each composed by " << worst_cost->events << " human events (`"
       << worst_cost->file << "`), the cost of the plan increased by "
       << (std::isfinite(max_cost_up) ? fmt("%.2f", 100 * max_cost_up) + " %" : std::string("an infinite ratio (from 0)"))
       << " compared to the one generated by brute force.\n";
  }
  if (above > 0)
    md << "- **Anomaly**: in " << above
       << " problems the value with domain knowledge is above the exhaustive optimum (search control can only remove "
          "policies: this is a bug).\n";
  md << '\n';
}

double cpu_of(const RunRecord& r) { return r.cpu_seconds; }
double expanded_of(const RunRecord& r) { return static_cast<double>(r.expanded); }

}  // namespace

std::string summary_markdown(const Setup& setup, const std::vector<RunRecord>& rows, const BenchTotals& totals) {
  std::vector<std::string> modes;
  for (const char* m : {"none", "domain"})
    if (std::any_of(rows.begin(), rows.end(), [m](const RunRecord& r) { return r.control == m; })) modes.emplace_back(m);
  std::ostringstream md;
  md << "# Bench `" << setup.name << "`\n\n";
  md << totals.problems << " problems (" << setup.domain << " domain, " << setup.rooms << " rooms; cells: agendas x "
     << "events per agenda), " << rows.size() << " runs. `none` = brute force (no search control), `domain` = the "
     << "domain's search-control rules; both exhaustive, each run single-threaded. CPU time is the search's, on its "
     << "own thread (`CLOCK_THREAD_CPUTIME_ID`), loading and grounding excluded.\n\n";
  md << "## Planning time (CPU seconds)\n\n";
  quartile_table(md, setup, rows, modes, cpu_of, "%.3g");
  md << "## Belief situations expanded\n\n";
  quartile_table(md, setup, rows, modes, expanded_of, "%.0f");
  comparison(md, rows);

  md << "## Statuses and verification\n\n";
  std::map<std::string, std::size_t> statuses;
  std::size_t verified = 0, rejected = 0;
  for (const RunRecord& r : rows) {
    if (r.status != "optimal") ++statuses[r.control + " " + r.status];
    verified += r.verified == "yes";
    rejected += r.verified == "no";
  }
  if (statuses.empty()) md << "- Every run ended `optimal`.\n";
  for (const auto& [k, n] : statuses) md << "- `" << k << "`: " << n << " runs\n";
  md << "- Independent evaluator (`planner::check_policy`): " << verified << " policies pass, " << rejected
     << " fail.\n\n";

  md << "## Totals\n\n";
  double cpu_none = 0, cpu_domain = 0;
  const RunRecord* peak = nullptr;
  for (const RunRecord& r : rows) {
    (r.control == "none" ? cpu_none : cpu_domain) += r.cpu_seconds;
    if (!peak || r.peak_bytes > peak->peak_bytes) peak = &r;
  }
  md << "- Wall time of this bench: " << fmt("%.1f", totals.wall_seconds) << " s";
  if (totals.generate_seconds > 0) md << " (generation " << fmt("%.1f", totals.generate_seconds) << " s)";
  md << "\n- CPU time of the searches: none " << fmt("%.2f", cpu_none) << " s, domain " << fmt("%.2f", cpu_domain) << " s\n";
  if (peak)
    md << "- Max peak search memory (`SearchStats::peak_bytes`): " << fmt("%.1f", static_cast<double>(peak->peak_bytes) / 1048576.0)
       << " MiB (`" << peak->file << "`, " << peak->control << ")\n";
  md << "- Max resident set size of the bench process: " << fmt("%.1f", static_cast<double>(totals.max_rss_kib) / 1024.0)
     << " MiB\n";
  return md.str();
}

bool write_plot(const std::string& dir, const Setup& setup, const std::vector<RunRecord>& rows,
                const ToolRunner& run_tool, std::string& message) {
  const std::vector<Cell> all = cells(setup);
  std::ostringstream gp;
  gp << "# Box plots of the CPU time per problem, like Figures 3-6 of the paper. Written by cohabit bench.\n"
     << "set terminal pngcairo size 1000,900 font ',10'\nset output '" << setup.name << ".png'\n"
     << "set multiplot layout 2,1 title '" << setup.name << ": planning time per problem (CPU seconds)'\n"
     << "set style fill solid 0.3 border -1\nset style boxplot outliers pointtype 7\nset boxwidth 0.5\n"
     << "set pointsize 0.5\nunset key\nset grid ytics\nset ylabel 'CPU seconds'\n"
     << "set xlabel 'human agendas x events per agenda'\nset xrange [0.5:" << all.size() << ".5]\nset xtics (";
  for (std::size_t i = 0; i < all.size(); ++i)
    gp << (i ? ", " : "") << '"' << all[i].first << 'x' << all[i].second << "\" " << i + 1;
  gp << ")\n";
  bool any = false;
  for (const char* mode : {"none", "domain"}) {
    const std::string data = setup.name + "-" + mode + ".dat";
    std::ostringstream dat, plot;
    int block = 0;
    double lo = INFINITY, hi = 0;
    for (std::size_t i = 0; i < all.size(); ++i) {
      std::vector<double> v;
      for (const RunRecord& r : rows)
        if (r.control == mode && r.agendas == all[i].first && r.events == all[i].second)
          v.push_back(std::max(r.cpu_seconds, 1e-6));
      if (v.empty()) continue;
      dat << "# " << all[i].first << " agendas x " << all[i].second << " events\n";
      for (const double x : v) dat << fmt("%.6f", x) << '\n';
      dat << "\n\n";
      plot << (block ? ", " : "plot ") << "'" << data << "' index " << block << " using (" << i + 1 << "):1 with boxplot lc rgb '#4060c0'";
      ++block;
      lo = std::min(lo, *std::min_element(v.begin(), v.end()));
      hi = std::max(hi, *std::max_element(v.begin(), v.end()));
    }
    if (block == 0) continue;
    any = true;
    if (!write_file_atomically((fs::path(dir) / data).string(), dat.str())) {
      message = "cannot write " + (fs::path(dir) / data).string();
      return false;
    }
    gp << "set title '" << (std::string(mode) == "none" ? "brute force (no search control)" : "domain knowledge (search control)") << "'\n";
    gp << (hi / lo > 100 ? "set logscale y\nset format y '10^{%T}'\n" : "unset logscale y\nset format y '%g'\n")
       << plot.str() << '\n';
  }
  gp << "unset multiplot\n";
  if (!any) {
    message = "no runs to plot";
    return false;
  }
  const std::string script = setup.name + "-plot.gp";
  if (!write_file_atomically((fs::path(dir) / script).string(), gp.str())) {
    message = "cannot write " + (fs::path(dir) / script).string();
    return false;
  }
  if (!run_tool) {
    message = "no tool runner: skipped the plot; the script is " + (fs::path(dir) / script).string();
    return false;
  }
  const ToolRun run = run_tool({"gnuplot", script}, dir);
  if (!run.found) {
    message = "gnuplot not found (apt-get install gnuplot-nox): skipped the plot; the script is " +
              (fs::path(dir) / script).string();
    return false;
  }
  const std::string log = setup.name + "-plot.log";
  // gnuplot's messages (it writes them on stderr) are kept next to the plot.
  write_file_atomically((fs::path(dir) / log).string(), run.error_text);
  if (run.exit_code != 0) {
    message = "gnuplot failed on " + (fs::path(dir) / script).string() + " (see " + (fs::path(dir) / log).string() + ")";
    return false;
  }
  return true;
}

}  // namespace cohabit::experiments
