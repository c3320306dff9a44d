// The sweep's grid, seeds and rows (experiments/sweep.h): what is run, and results.csv's lines.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiments/parameters.h"
#include "experiments/sweep.h"
#include "sim/human.h"
#include "sim/rng.h"
#include "sim/sensors.h"

namespace cohabit::experiments {

namespace {

/// The shortest text that reads back as exactly `v` ("0.2", not "0.20000000000000001").
std::string number(double v) { return parameter_text(v); }

std::string shell_quoted(const std::string& s) {
  const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("/._-+=:,@").find(c) != std::string_view::npos;
  });
  if (plain) return s;
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string csv_quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// Splits a CSV line (double-quoted cells may hold commas and doubled quotes); nullopt when a
/// quote is left open.
std::optional<std::vector<std::string>> split_csv(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  if (quoted) return std::nullopt;
  return cells;
}

std::optional<double> read_double(const std::string& s) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

template <typename Int>
std::optional<Int> read_int(const std::string& s) {
  Int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

constexpr std::size_t kColumns = 21;  // sweep_header()

}  // namespace

std::string check_spec(const SweepSpec& spec) {
  if (spec.noise.empty()) return "--noise needs at least one level";
  if (spec.sigma.empty()) return "--sigma needs at least one spread";
  if (spec.controllers.empty()) return "--controllers needs at least one controller";
  if (spec.runs < 1 || spec.runs > 1'000'000) return "--runs must be a whole number from 1 to 1000000";
  if (spec.jobs < 1 || spec.jobs > 1024) return "--jobs must be a whole number from 1 to 1024";
  if (spec.shards < 1 || spec.shard < 1 || spec.shard > spec.shards) return "--shard must be I/N with 1 <= I <= N";
  for (const double n : spec.noise)
    if (!(n >= 0 && n <= sim::kMaxNoise))
      return "a noise level must be a number from 0 to " + number(sim::kMaxNoise) + ", got " + number(n);
  for (const double s : spec.sigma)
    if (!(s >= 0 && s <= sim::kMaxRelativeSigma))
      return "a duration spread (--sigma) must be a number from 0 to " + number(sim::kMaxRelativeSigma) + ", got " +
             number(s);
  std::vector<executor::ControllerKind> seen = spec.controllers;
  std::sort(seen.begin(), seen.end());
  if (std::adjacent_find(seen.begin(), seen.end()) != seen.end()) return "--controllers names a controller twice";
  std::vector<std::string> agendas = spec.agendas;
  std::sort(agendas.begin(), agendas.end());
  if (std::adjacent_find(agendas.begin(), agendas.end()) != agendas.end()) return "--agendas names an agenda twice";
  return "";
}

std::vector<std::string> sweep_agendas(const SweepSpec& spec, const executor::Scenario& scenario) {
  return spec.agendas.empty() ? std::vector<std::string>{scenario.def.true_agenda} : spec.agendas;
}

std::uint64_t cell_seed(std::uint64_t base, double noise, const std::string& agenda, double sigma, int run) {
  return sim::stream_seed(base, "sweep/noise=" + number(noise) + "/agenda=" + agenda + "/sigma=" + number(sigma) +
                                    "/run=" + std::to_string(run));
}

std::vector<SweepCell> cells(const SweepSpec& spec) {
  std::vector<SweepCell> out;
  for (const double sigma : spec.sigma)
    for (const double noise : spec.noise)
      for (const std::string& agenda : spec.agendas)
        for (int run = 1; run <= spec.runs; ++run)
          out.push_back({sigma, noise, agenda, run, cell_seed(spec.seed, noise, agenda, sigma, run)});
  return out;
}

std::vector<SweepCell> shard_cells(const SweepSpec& spec) {
  std::vector<SweepCell> all = cells(spec);
  std::vector<SweepCell> out;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(spec.shards)) == spec.shard - 1) out.push_back(all[i]);
  return out;
}

executor::EpisodeOptions episode_options(const SweepCell& cell, executor::ControllerKind controller) {
  executor::EpisodeOptions o;
  o.controller = controller;
  o.seed = cell.seed;
  o.noise = cell.noise;
  o.true_agenda = cell.agenda;
  o.sigma = cell.sigma;
  return o;
}

SweepRow make_row(const SweepSpec& spec, const SweepCell& cell, executor::ControllerKind controller,
                  const executor::EpisodeResult& r) {
  SweepRow row;
  row.cell = cell;
  row.controller = std::string(executor::to_string(controller));
  row.outcome = std::string(executor::to_string(r.outcome));
  row.success_degree = r.success_degree;
  row.goals = static_cast<int>(r.goals.size());
  row.goals_achieved = static_cast<int>(std::count_if(r.goals.begin(), r.goals.end(), [](const auto& g) { return g.achieved; }));
  row.shared_minutes = r.shared_room_minutes;
  row.violation_seconds = r.constraint_violation_seconds;
  row.contacts = static_cast<std::int64_t>(r.contacts);
  row.replans = static_cast<std::int64_t>(r.replan_count);
  row.planning_seconds = r.planning_seconds;
  for (const executor::ReplanRecord& replan : r.replans) row.replan_seconds += replan.seconds;
  if (r.recognition) {
    row.activity_accuracy = r.recognition->activity_accuracy();
    row.agenda_delay = r.recognition->delay_minutes();
  }
  row.robot_cost = r.robot_cost;
  row.command = "cohabit run " + shell_quoted(spec.scenario_path) + " --controller " + row.controller + " --agenda " +
                shell_quoted(cell.agenda) + " --noise " + number(cell.noise) + " --sigma " + number(cell.sigma) +
                " --seed " + std::to_string(cell.seed) + " --no-frames --out sweep-row";
  return row;
}

const char* sweep_header() {
  return "sigma,noise,agenda,run,seed,controller,outcome,success_degree,goals_achieved,goals,shared_minutes,"
         "violation_seconds,contacts,replans,planning_seconds,replan_seconds,cpu_seconds,activity_accuracy,agenda_delay_minutes,robot_cost,command";
}

std::string format_row(const SweepRow& r) {
  const auto opt = [](const std::optional<double>& v) { return v ? number(*v) : std::string(); };
  std::ostringstream o;
  o << number(r.cell.sigma) << ',' << number(r.cell.noise) << ',' << csv_quoted(r.cell.agenda) << ',' << r.cell.run << ','
    << r.cell.seed << ',' << r.controller << ',' << r.outcome << ',' << number(r.success_degree) << ','
    << r.goals_achieved << ',' << r.goals << ',' << number(r.shared_minutes) << ',' << r.violation_seconds << ','
    << r.contacts << ',' << r.replans << ',' << number(r.planning_seconds) << ','
    << number(r.replan_seconds) << ',' << number(r.cpu_seconds) << ',' << opt(r.activity_accuracy) << ','
    << opt(r.agenda_delay) << ',' << number(r.robot_cost) << ',' << csv_quoted(r.command) << '\n';
  return o.str();
}

std::optional<SweepRow> parse_row(const std::string& line) {
  const auto cells = split_csv(line);
  if (!cells || cells->size() != kColumns) return std::nullopt;
  const std::vector<std::string>& c = *cells;
  SweepRow r;
  const auto sigma = read_double(c[0]);
  const auto noise = read_double(c[1]);
  const auto run = read_int<int>(c[3]);
  const auto seed = read_int<std::uint64_t>(c[4]);
  const auto degree = read_double(c[7]);
  const auto achieved = read_int<int>(c[8]);
  const auto goals = read_int<int>(c[9]);
  const auto shared = read_double(c[10]);
  const auto violation = read_int<std::int64_t>(c[11]);
  const auto contacts = read_int<std::int64_t>(c[12]);
  const auto replans = read_int<std::int64_t>(c[13]);
  const auto planning = read_double(c[14]);
  const auto replanning = read_double(c[15]);
  const auto cpu = read_double(c[16]);
  const auto cost = read_double(c[19]);
  if (!sigma || !noise || !run || !seed || !degree || !achieved || !goals || !shared || !violation || !contacts ||
      !replans || !planning || !replanning || !cpu || !cost || c[2].empty() || c[5].empty() || !executor::controller_from_string(c[5]))
    return std::nullopt;
  r.cell = {*sigma, *noise, c[2], *run, *seed};
  r.controller = c[5];
  r.outcome = c[6];
  r.success_degree = *degree;
  r.goals_achieved = *achieved;
  r.goals = *goals;
  r.shared_minutes = *shared;
  r.violation_seconds = *violation;
  r.contacts = *contacts;
  r.replans = *replans;
  r.planning_seconds = *planning;
  r.replan_seconds = *replanning;
  r.cpu_seconds = *cpu;
  if (!c[17].empty()) {
    r.activity_accuracy = read_double(c[17]);
    if (!r.activity_accuracy) return std::nullopt;
  }
  if (!c[18].empty()) {
    r.agenda_delay = read_double(c[18]);
    if (!r.agenda_delay) return std::nullopt;
  }
  r.robot_cost = *cost;
  r.command = c[20];
  return r;
}

void sort_rows(std::vector<SweepRow>& rows, const std::vector<executor::ControllerKind>& controllers) {
  const auto rank = [&](const std::string& name) {
    for (std::size_t i = 0; i < controllers.size(); ++i)
      if (executor::to_string(controllers[i]) == name) return i;
    return controllers.size();
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const SweepRow& a, const SweepRow& b) {
    return std::make_tuple(a.cell.sigma, a.cell.noise, a.cell.agenda, a.cell.run, rank(a.controller)) <
           std::make_tuple(b.cell.sigma, b.cell.noise, b.cell.agenda, b.cell.run, rank(b.controller));
  });
}

std::string spec_json(const SweepSpec& spec) {
  nlohmann::json j;
  j["scenario"] = spec.scenario_path;
  j["noise"] = spec.noise;
  std::vector<std::string> controllers;
  for (const auto c : spec.controllers) controllers.emplace_back(executor::to_string(c));
  j["controllers"] = controllers;
  j["runs"] = spec.runs;
  j["agendas"] = spec.agendas;
  j["sigma"] = spec.sigma;
  j["seed"] = spec.seed;
  j["shards"] = spec.shards;
  j["shard"] = spec.shard;
  return j.dump(2) + "\n";
}

std::optional<SweepSpec> parse_spec_json(const std::string& text, std::string& error) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    SweepSpec s;
    s.scenario_path = j.at("scenario").get<std::string>();
    s.noise = j.at("noise").get<std::vector<double>>();
    s.controllers.clear();
    for (const std::string& name : j.at("controllers").get<std::vector<std::string>>()) {
      const auto c = executor::controller_from_string(name);
      if (!c) {
        error = "unknown controller '" + name + "'";
        return std::nullopt;
      }
      s.controllers.push_back(*c);
    }
    s.runs = j.at("runs").get<int>();
    s.agendas = j.at("agendas").get<std::vector<std::string>>();
    s.sigma = j.at("sigma").get<std::vector<double>>();
    s.seed = j.at("seed").get<std::uint64_t>();
    s.shards = j.at("shards").get<int>();
    s.shard = j.at("shard").get<int>();
    if (const std::string bad = check_spec(s); !bad.empty()) {
      error = bad;
      return std::nullopt;
    }
    return s;
  } catch (const nlohmann::json::exception& e) {
    error = std::string("not a sweep description: ") + e.what();
    return std::nullopt;
  }
}

namespace {

/// The parameters that define a sweep (experiments/parameters.h), the shard last when it counts.
Parameters spec_parameters(const SweepSpec& spec, bool with_shard) {
  std::vector<std::string> controllers;
  for (const auto c : spec.controllers) controllers.emplace_back(executor::to_string(c));
  Parameters out{{"scenario", spec.scenario_path},
                 {"noise", parameter_text(spec.noise)},
                 {"controllers", parameter_text(controllers)},
                 {"runs", std::to_string(spec.runs)},
                 {"agendas", parameter_text(spec.agendas)},
                 {"sigma", parameter_text(spec.sigma)},
                 {"seed", std::to_string(spec.seed)},
                 {"shards", std::to_string(spec.shards)}};
  if (with_shard) out.push_back({"shard", std::to_string(spec.shard)});
  return out;
}

}  // namespace

std::string spec_difference(const SweepSpec& here, const SweepSpec& there, bool with_shard) {
  return parameter_difference(spec_parameters(here, with_shard), spec_parameters(there, with_shard));
}

}  // namespace cohabit::experiments
