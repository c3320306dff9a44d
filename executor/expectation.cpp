#include "executor/expectation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace cohabit::executor {

namespace {

/// How many decimals a number is written with ("0.9995" -> 4, "1" -> 0, "1e-3" -> 3).
int decimals_of(const std::string& text) {
  const std::size_t point = text.find('.');
  const std::size_t exp = text.find_first_of("eE");
  int n = 0;
  if (point != std::string::npos) n = static_cast<int>((exp == std::string::npos ? text.size() : exp) - point - 1);
  if (exp != std::string::npos) {
    // An exponent shifts the decimals: 1.5e-3 has 4.
    const int e = std::atoi(text.c_str() + exp + 1);
    n -= e;
  }
  return std::clamp(n, 0, 12);
}

std::string number_text(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

bool compare(CompareOp op, double measured, double bound) {
  const double tolerance = 1e-9 * std::max(1.0, std::fabs(bound));
  switch (op) {
    case CompareOp::ge: return measured >= bound - tolerance;
    case CompareOp::le: return measured <= bound + tolerance;
    case CompareOp::eq: return std::fabs(measured - bound) <= tolerance;
    case CompareOp::ne: return std::fabs(measured - bound) > tolerance;
    case CompareOp::gt: return measured > bound + tolerance;
    case CompareOp::lt: return measured < bound - tolerance;
  }
  return false;
}

}  // namespace

const std::vector<FigureInfo>& expect_figures() {
  static const std::vector<FigureInfo> figures = {
      {"outcome", FigureKind::word, "how the controller ended",
       {"success", "failure", "unexpected-observation", "command-failed", "retreated", "running"}},
      {"success-degree", FigureKind::real, "the achieved goals' weights, summed", {}},
      {"goals-achieved", FigureKind::count, "goals achieved", {}},
      {"simulated-minutes", FigureKind::real, "how long the run lasted", {}},
      {"planned-value", FigureKind::real, "the first policy's expected success degree", {}},
      {"planned-cost", FigureKind::real, "the first policy's expected cost", {}},
      {"robot-cost", FigureKind::real, "the executed actions' costs", {}},
      {"shared-room-minutes", FigureKind::real, "minutes robot and human shared a room", {}},
      {"constraint-violation-seconds", FigureKind::count, "seconds an interaction constraint was broken", {}},
      {"contacts", FigureKind::count, "physical contacts between robot and human", {}},
      {"battery", FigureKind::real, "the robot's battery at the end (0..1)", {}},
      {"robot-distance-m", FigureKind::real, "metres the robot drove", {}},
      {"human-distance-m", FigureKind::real, "metres the human walked", {}},
      {"planning-status", FigureKind::word, "how the first plan's search ended",
       {"optimal", "threshold", "budget", "none"}},
      {"replans", FigureKind::count, "plans the monitor switched to after the first", {}},
      {"policy-nodes-visited", FigureKind::count, "policy nodes entered", {}},
      {"activity-accuracy", FigureKind::real, "the recognizer's activity accuracy (layer 3)", {}},
      {"hmm-activity-accuracy", FigureKind::real, "the HMM's activity accuracy (layer 2)", {}},
      {"agenda-delay-minutes", FigureKind::real, "minutes from the agendas parting to the truth most probable", {}},
      {"completions-detected", FigureKind::count, "activity ends the recognizer detected", {}},
      {"branch-taken", FigureKind::branches, "a branch the policy took (relax-complete, nothing-observed)", {}},
  };
  return figures;
}

const FigureInfo* find_figure(std::string_view name) {
  for (const FigureInfo& f : expect_figures())
    if (f.name == name) return &f;
  return nullptr;
}

std::string_view to_string(CompareOp op) noexcept {
  switch (op) {
    case CompareOp::ge: return ">=";
    case CompareOp::le: return "<=";
    case CompareOp::eq: return "==";
    case CompareOp::ne: return "!=";
    case CompareOp::gt: return ">";
    case CompareOp::lt: return "<";
  }
  return "?";
}

std::vector<std::string> branches_taken(const sim::EventLog& log) {
  std::vector<std::string> out;
  for (const sim::Event& e : log.events()) {
    if (e.kind != "policy-edge" || e.detail("branch") != "true") continue;
    const std::string observed = e.detail("observed");  // "relax, go(hall)"
    if (observed.empty()) {
      out.emplace_back("nothing-observed");
      continue;
    }
    std::size_t start = 0;
    while (start <= observed.size()) {
      std::size_t end = observed.find(", ", start);
      if (end == std::string::npos) end = observed.size();
      if (end > start) out.push_back(observed.substr(start, end - start) + "-complete");
      start = end + 2;
    }
  }
  return out;
}

Measured measure(const EpisodeResult& r, const std::vector<std::string>& branches, std::string_view name) {
  Measured m;
  const auto number = [&](double v) {
    m.number = v;
    return m;
  };
  const auto word = [&](std::string w) {
    m.words = {std::move(w)};
    return m;
  };
  const auto recognized = [&](auto get) {
    if (!r.recognition) {
      m.known = false;
      return m;
    }
    return number(get(*r.recognition));
  };
  if (name == "outcome") return word(std::string(to_string(r.outcome)));
  if (name == "success-degree") return number(r.success_degree);
  if (name == "goals-achieved")
    return number(static_cast<double>(std::count_if(r.goals.begin(), r.goals.end(), [](const GoalResult& g) { return g.achieved; })));
  if (name == "simulated-minutes") return number(r.simulated_minutes);
  if (name == "planned-value") return number(r.planned_value);
  if (name == "planned-cost") return number(r.planned_cost);
  if (name == "robot-cost") return number(r.robot_cost);
  if (name == "shared-room-minutes") return number(r.shared_room_minutes);
  if (name == "constraint-violation-seconds") return number(static_cast<double>(r.constraint_violation_seconds));
  if (name == "contacts") return number(static_cast<double>(r.contacts));
  if (name == "battery") return number(r.battery);
  if (name == "robot-distance-m") return number(r.robot_distance_m);
  if (name == "human-distance-m") return number(r.human_distance_m);
  if (name == "planning-status") return word(r.planning_status ? planner::to_string(*r.planning_status) : "none");
  if (name == "replans") return number(static_cast<double>(r.replan_count));
  if (name == "policy-nodes-visited") return number(static_cast<double>(r.policy_nodes_visited));
  if (name == "activity-accuracy") return recognized([](const RecognitionScore& s) { return s.activity_accuracy(); });
  if (name == "hmm-activity-accuracy") return recognized([](const RecognitionScore& s) { return s.hmm_activity_accuracy(); });
  if (name == "completions-detected")
    return recognized([](const RecognitionScore& s) { return static_cast<double>(s.completions); });
  if (name == "agenda-delay-minutes") {
    const std::optional<double> d = r.recognition ? r.recognition->delay_minutes() : std::nullopt;
    if (!d) {
      m.known = false;
      return m;
    }
    return number(*d);
  }
  if (name == "branch-taken") {
    m.words = branches;
    return m;
  }
  throw std::invalid_argument("no figure '" + std::string(name) + "'");
}

Verdict judge(const Bound& bound, const Measured& measured) {
  const FigureInfo* figure = find_figure(bound.figure);
  if (figure == nullptr) throw std::invalid_argument("no figure '" + bound.figure + "'");
  Verdict v;
  v.bound = std::string(to_string(bound.op)) + " " + bound.text;
  if (!measured.known) {
    v.measured = "not measured";
    return v;
  }
  switch (figure->kind) {
    case FigureKind::real:
    case FigureKind::count: {
      const int decimals = figure->kind == FigureKind::count ? decimals_of(bound.text)
                                                             : std::max(3, decimals_of(bound.text));
      v.measured = number_text(measured.number, decimals);
      v.passed = compare(bound.op, measured.number, bound.number);
      break;
    }
    case FigureKind::word:
    case FigureKind::branches: {
      const bool any = std::find(measured.words.begin(), measured.words.end(), bound.text) != measured.words.end();
      v.passed = bound.op == CompareOp::eq ? any : bound.op == CompareOp::ne && !any;
      for (const std::string& w : measured.words) v.measured += (v.measured.empty() ? "" : ",") + w;
      if (v.measured.empty()) v.measured = "none";
      break;
    }
  }
  return v;
}

}  // namespace cohabit::executor
