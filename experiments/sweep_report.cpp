// summary.md and the plots of `cohabit sweep` (experiments/sweep_report.h).
#include "experiments/sweep_report.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "experiments/file_io.h"

namespace cohabit::experiments {

namespace fs = std::filesystem;

namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string interval_text(const Interval& i, const char* format) {
  if (i.n == 0) return "–";
  if (i.n < 2) return fmt(format, i.mean);
  return fmt(format, i.mean) + " [" + fmt(format, i.low) + ", " + fmt(format, i.high) + "]";
}

/// The cell of a row (the pairing key across controllers).
using CellKey = std::tuple<double, double, std::string, int>;
CellKey key_of(const SweepRow& r) { return {r.cell.sigma, r.cell.noise, r.cell.agenda, r.cell.run}; }

std::vector<double> values(const std::vector<const SweepRow*>& rows, const Metric& m) {
  std::vector<double> out;
  for (const SweepRow* r : rows)
    if (const auto v = m.value(*r)) out.push_back(*v);
  return out;
}

/// Rows per (sigma, noise, controller name).
using Groups = std::map<std::tuple<double, double, std::string>, std::vector<const SweepRow*>>;
Groups group(const std::vector<SweepRow>& rows) {
  Groups g;
  for (const SweepRow& r : rows) g[{r.cell.sigma, r.cell.noise, r.controller}].push_back(&r);
  return g;
}

/// Paired differences (controller - human-aware) of metric `m` at (sigma, noise).
Interval paired(const std::vector<SweepRow>& rows, double sigma, double noise, const std::string& controller, const Metric& m) {
  std::map<CellKey, double> base;
  for (const SweepRow& r : rows)
    if (r.cell.sigma == sigma && r.cell.noise == noise && r.controller == "human-aware")
      if (const auto v = m.value(r)) base[key_of(r)] = *v;
  std::vector<double> diffs;
  for (const SweepRow& r : rows) {
    if (r.cell.sigma != sigma || r.cell.noise != noise || r.controller != controller) continue;
    const auto v = m.value(r);
    const auto b = base.find(key_of(r));
    if (v && b != base.end()) diffs.push_back(*v - b->second);
  }
  return summarize(diffs);
}

const Metric& metric(const char* column) {
  for (const Metric& m : sweep_metrics())
    if (std::string(m.column) == column) return m;
  return sweep_metrics().front();
}

std::string noise_list(const std::vector<double>& levels) {
  std::string out;
  for (std::size_t i = 0; i < levels.size(); ++i)
    out += (i == 0 ? "" : i + 1 == levels.size() ? " and " : ", ") + fmt("%g", levels[i]);
  return out;
}

/// The paragraph: for each controller, where its paired difference against human-aware in shared
/// minutes and success degree excludes 0; then how human-aware and the recognizer degrade.
std::string plain_words(const SweepSpec& spec, const std::vector<SweepRow>& rows, double sigma) {
  std::ostringstream o;
  const Groups groups = group(rows);
  const bool has_base = std::find(spec.controllers.begin(), spec.controllers.end(), executor::ControllerKind::human_aware) !=
                        spec.controllers.end();
  const Metric& shared = metric("shared_minutes");
  const Metric& degree = metric("success_degree");
  const Metric& accuracy = metric("activity_accuracy");
  if (has_base) {
    for (const auto c : spec.controllers) {
      const std::string name(executor::to_string(c));
      if (name == "human-aware") continue;
      std::vector<double> more, less, worse, better;
      for (const double noise : spec.noise) {
        const Interval s = paired(rows, sigma, noise, name, shared);
        const Interval d = paired(rows, sigma, noise, name, degree);
        if (s.n >= 2 && s.low > 0) more.push_back(noise);
        if (s.n >= 2 && s.high < 0) less.push_back(noise);
        if (d.n >= 2 && d.high < 0) worse.push_back(noise);
        if (d.n >= 2 && d.low > 0) better.push_back(noise);
      }
      o << "- **" << name << "** ";
      std::vector<std::string> parts;
      if (!more.empty()) parts.push_back("shares more time with the human than human-aware at noise " + noise_list(more));
      if (!less.empty()) parts.push_back("shares less than human-aware at noise " + noise_list(less));
      if (!worse.empty()) parts.push_back("reaches a lower success degree at noise " + noise_list(worse));
      if (!better.empty()) parts.push_back("a higher success degree at noise " + noise_list(better));
      if (parts.empty()) {
        o << "is not told apart from human-aware on shared minutes or success degree at any noise level (every "
             "paired 95 % interval holds 0).\n";
      } else {
        for (std::size_t i = 0; i < parts.size(); ++i) o << (i == 0 ? "" : "; ") << parts[i];
        o << " (paired 95 % intervals excluding 0)";
        std::vector<double> all = more;
        all.insert(all.end(), less.begin(), less.end());
        all.insert(all.end(), worse.begin(), worse.end());
        all.insert(all.end(), better.begin(), better.end());
        std::sort(all.begin(), all.end());
        all.erase(std::unique(all.begin(), all.end()), all.end());
        o << (all.size() < spec.noise.size() ? "; at the other noise levels no difference is significant.\n" : ".\n");
      }
    }
  }
  for (const auto c : spec.controllers) {
    const std::string name(executor::to_string(c));
    const auto first = groups.find({sigma, spec.noise.front(), name});
    const auto last = groups.find({sigma, spec.noise.back(), name});
    if (first == groups.end() || last == groups.end() || spec.noise.size() < 2) continue;
    if (name != "human-aware") continue;
    const Interval a = summarize(values(first->second, degree));
    const Interval b = summarize(values(last->second, degree));
    const Interval sa = summarize(values(first->second, shared));
    const Interval sb = summarize(values(last->second, shared));
    o << "- From noise " << fmt("%g", spec.noise.front()) << " to " << fmt("%g", spec.noise.back())
      << ", human-aware's mean success degree goes from " << fmt("%.3f", a.mean) << " to " << fmt("%.3f", b.mean)
      << " and its mean shared time from " << fmt("%.2f", sa.mean) << " to " << fmt("%.2f", sb.mean) << " minutes";
    const Interval ra = summarize(values(first->second, accuracy));
    const Interval rb = summarize(values(last->second, accuracy));
    if (ra.n > 0 && rb.n > 0)
      o << ", while the recognizer's activity accuracy goes from " << fmt("%.3f", ra.mean) << " to " << fmt("%.3f", rb.mean);
    o << ".\n";
  }
  return o.str();
}

}  // namespace

Interval summarize(const std::vector<double>& v) {
  Interval i;
  i.n = v.size();
  if (v.empty()) return i;
  double sum = 0;
  for (const double x : v) sum += x;
  i.mean = sum / static_cast<double>(v.size());
  i.low = i.high = i.mean;
  if (v.size() < 2) return i;
  double ss = 0;
  for (const double x : v) ss += (x - i.mean) * (x - i.mean);
  const double sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  const boost::math::students_t t(static_cast<double>(v.size() - 1));
  const double half = boost::math::quantile(t, 0.975) * sd / std::sqrt(static_cast<double>(v.size()));
  i.low = i.mean - half;
  i.high = i.mean + half;
  return i;
}

const std::vector<Metric>& sweep_metrics() {
  static const std::vector<Metric> metrics = {
      {"success degree", "success_degree", [](const SweepRow& r) -> std::optional<double> { return r.success_degree; }},
      {"shared minutes", "shared_minutes", [](const SweepRow& r) -> std::optional<double> { return r.shared_minutes; }},
      {"constraint-violation seconds", "violation_seconds",
       [](const SweepRow& r) -> std::optional<double> { return static_cast<double>(r.violation_seconds); }},
      {"contacts", "contacts", [](const SweepRow& r) -> std::optional<double> { return static_cast<double>(r.contacts); }},
      {"replans", "replans", [](const SweepRow& r) -> std::optional<double> { return static_cast<double>(r.replans); }},
      {"robot cost", "robot_cost", [](const SweepRow& r) -> std::optional<double> { return r.robot_cost; }},
      {"recognizer activity accuracy", "activity_accuracy",
       [](const SweepRow& r) -> std::optional<double> { return r.activity_accuracy; }},
      {"agenda delay (minutes)", "agenda_delay_minutes", [](const SweepRow& r) -> std::optional<double> { return r.agenda_delay; }},
      {"planning seconds (first plan)", "planning_seconds",
       [](const SweepRow& r) -> std::optional<double> { return r.planning_seconds; }},
      {"replanning seconds (the monitor's)", "replan_seconds",
       [](const SweepRow& r) -> std::optional<double> { return r.replan_seconds; }},
      {"CPU seconds of the run", "cpu_seconds", [](const SweepRow& r) -> std::optional<double> { return r.cpu_seconds; }},
  };
  return metrics;
}

std::string summary_markdown(const SweepSpec& spec, const std::vector<SweepRow>& rows) {
  std::ostringstream o;
  const Groups groups = group(rows);
  o << "# Sweep: " << spec.scenario_path << "\n\n";
  o << "Grid: noise " << noise_list(spec.noise) << "; duration spread (sigma) " << noise_list(spec.sigma) << "; agendas ";
  if (spec.agendas.empty()) o << "(the scenario's)";
  for (std::size_t i = 0; i < spec.agendas.size(); ++i) o << (i ? ", " : "") << spec.agendas[i];
  o << "; " << spec.runs << " runs per cell; base seed " << spec.seed << "; " << rows.size() << " rows.\n\n";
  o << "Each cell is shown as mean [95 % confidence interval], the Student-t interval mean ± t(0.975, n − 1)·s/√n "
       "over the cell's runs (agendas pooled; the t quantile from Boost.Math); a single run has no interval. The "
       "paired differences take each controller's run minus human-aware's run on the same seed (same human, same "
       "sensor noise) and give the same interval over those differences.\n\n";
  const bool paired_ok = std::find(spec.controllers.begin(), spec.controllers.end(), executor::ControllerKind::human_aware) !=
                         spec.controllers.end();
  for (const double sigma : spec.sigma) {
    o << "## Durations: sigma " << fmt("%g", sigma) << (sigma == 0 ? " (exact)" : "") << "\n\n";
    for (const Metric& m : sweep_metrics()) {
      o << "### " << m.name << "\n\n| noise |";
      for (const auto c : spec.controllers) o << ' ' << executor::to_string(c) << " |";
      o << "\n|---|";
      for (std::size_t i = 0; i < spec.controllers.size(); ++i) o << "---|";
      o << '\n';
      const bool big = std::string(m.column) == "violation_seconds";
      const char* format = big ? "%.0f" : std::string(m.column) == "success_degree" || std::string(m.column) == "activity_accuracy" ? "%.3f" : "%.2f";
      for (const double noise : spec.noise) {
        o << "| " << fmt("%g", noise) << " |";
        for (const auto c : spec.controllers) {
          const auto g = groups.find({sigma, noise, std::string(executor::to_string(c))});
          o << ' ' << (g == groups.end() ? std::string("–") : interval_text(summarize(values(g->second, m)), format)) << " |";
        }
        o << '\n';
      }
      o << '\n';
    }
    if (paired_ok && spec.controllers.size() > 1) {
      o << "### Paired differences against human-aware (controller − human-aware, same seeds)\n\n"
           "| noise | controller | Δ success degree | Δ shared minutes | Δ replans |\n|---|---|---|---|---|\n";
      for (const double noise : spec.noise)
        for (const auto c : spec.controllers) {
          const std::string name(executor::to_string(c));
          if (name == "human-aware") continue;
          o << "| " << fmt("%g", noise) << " | " << name << " | "
            << interval_text(paired(rows, sigma, noise, name, metric("success_degree")), "%+.3f") << " | "
            << interval_text(paired(rows, sigma, noise, name, metric("shared_minutes")), "%+.2f") << " | "
            << interval_text(paired(rows, sigma, noise, name, metric("replans")), "%+.2f") << " |\n";
        }
      o << '\n';
    }
    o << "### What the numbers say\n\n" << plain_words(spec, rows, sigma) << '\n';
  }
  return o.str();
}

bool write_sweep_plots(const std::string& dir, const SweepSpec& spec, const std::vector<SweepRow>& rows,
                       const ToolRunner& run_tool, std::vector<std::string>& written, std::string& message) {
  const Groups groups = group(rows);
  struct Plot {
    const char* file;
    const char* column;
    const char* ylabel;
  };
  const Plot plots[] = {{"sweep-degree", "success_degree", "success degree"},
                        {"sweep-shared", "shared_minutes", "minutes shared with the human"},
                        {"sweep-replans", "replans", "replans per run"},
                        {"sweep-accuracy", "activity_accuracy", "recognizer activity accuracy"}};
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << 500 + 450 * spec.sigma.size() << ",600 font ',10'\nset key top left\nset grid\n"
        "set xlabel 'recognizer noise (knob)'\nset offsets 0.1, 0.1, 0, 0\n";
  for (const Plot& p : plots) {
    const Metric& m = metric(p.column);
    std::ostringstream data;
    // Blocks of the data file, sigma-major; per panel (a spread) its blocks and their controllers.
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> panels;  // (block, controller index)
    std::size_t blocks = 0;
    for (const double sigma : spec.sigma) {
      panels.emplace_back();
      for (std::size_t ci = 0; ci < spec.controllers.size(); ++ci) {
        const std::string name(executor::to_string(spec.controllers[ci]));
        std::ostringstream block;
        for (const double noise : spec.noise) {
          const auto g = groups.find({sigma, noise, name});
          if (g == groups.end()) continue;
          const Interval i = summarize(values(g->second, m));
          if (i.n == 0) continue;
          block << fmt("%g", noise) << ' ' << fmt("%.6g", i.mean) << ' ' << fmt("%.6g", i.low) << ' ' << fmt("%.6g", i.high) << '\n';
        }
        if (block.str().empty()) continue;
        data << block.str() << "\n\n";
        panels.back().emplace_back(blocks++, ci);
      }
    }
    const std::string data_file = std::string(p.file) + ".dat";
    if (!write_file_atomically((fs::path(dir) / data_file).string(), data.str())) {
      message = "cannot write " + (fs::path(dir) / data_file).string();
      return false;
    }
    written.push_back((fs::path(dir) / data_file).string());
    if (blocks == 0) continue;
    gp << "set output '" << p.file << ".png'\nset ylabel '" << p.ylabel << "'\n";
    gp << "set multiplot layout 1," << panels.size() << " title '" << spec.scenario_path << ": " << p.ylabel
       << " (mean and 95 % interval per noise level)'\n";
    for (std::size_t k = 0; k < panels.size(); ++k) {
      gp << "set title 'durations: sigma " << fmt("%g", spec.sigma[k]) << (spec.sigma[k] == 0 ? " (exact)" : "") << "'\n";
      if (panels[k].empty()) {
        gp << "plot NaN notitle\n";
        continue;
      }
      gp << "plot ";
      for (std::size_t b = 0; b < panels[k].size(); ++b) {
        const auto [block, ci] = panels[k][b];
        gp << (b ? ", " : "") << "'" << data_file << "' index " << block << " using 1:2:3:4 with yerrorlines lw 2 lc " << ci + 1
           << " title '" << executor::to_string(spec.controllers[ci]) << "'";
      }
      gp << "\n";
    }
    gp << "unset multiplot\n";
  }
  const std::string script = "sweep-plots.gp";
  if (!write_file_atomically((fs::path(dir) / script).string(), gp.str())) {
    message = "cannot write " + (fs::path(dir) / script).string();
    return false;
  }
  written.push_back((fs::path(dir) / script).string());
  if (!run_tool) {
    message = "no tool runner: skipped the plots; the script is " + (fs::path(dir) / script).string();
    return false;
  }
  const ToolRun run = run_tool({"gnuplot", script}, dir);
  if (!run.found) {
    message = "gnuplot not found (apt-get install gnuplot-nox): skipped the plots; the script is " + (fs::path(dir) / script).string();
    return false;
  }
  write_file_atomically((fs::path(dir) / "sweep-plots.log").string(), run.error_text);
  if (run.exit_code != 0) {
    message = "gnuplot failed on " + (fs::path(dir) / script).string() + " (see sweep-plots.log)";
    return false;
  }
  for (const Plot& p : plots)
    if (fs::exists(fs::path(dir) / (std::string(p.file) + ".png"))) written.push_back((fs::path(dir) / (std::string(p.file) + ".png")).string());
  return true;
}

}  // namespace cohabit::experiments
