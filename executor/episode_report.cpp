#include "executor/episode_report.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

namespace cohabit::executor {

namespace {

/// summary.json's "recognizer" block: which one, and how it did (null figures when unknown).
nlohmann::json recognition_summary(const EpisodeResult& r) {
  nlohmann::json j = {{"kind", std::string(to_string(r.recognizer))}};
  if (!r.recognition) return j;
  const RecognitionScore& s = *r.recognition;
  const auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  j["activity_accuracy"] = s.activity_accuracy();
  j["hmm_activity_accuracy"] = s.hmm_activity_accuracy();
  j["scored_minutes"] = s.slices;
  j["divergence_minute"] = opt(s.divergence_minute);
  j["true_agenda_most_probable_from_minute"] = opt(s.identified_minute);
  j["agenda_delay_minutes"] = opt(s.delay_minutes());
  j["completions_detected"] = s.completions;
  j["training_days"] = s.training.days;
  j["training_minutes"] = s.training.slices;
  nlohmann::json replans = nlohmann::json::array();
  for (const ReplanRecord& rec : r.replans) {
    nlohmann::json agendas = nlohmann::json::object();
    for (const recognition::AgendaProbability& a : rec.agendas) agendas[a.name] = a.probability;
    replans.push_back({{"minute", rec.minute},
                       {"reason", std::string(to_string(rec.reason))},
                       {"agendas", agendas},
                       {"value", rec.value},
                       {"cost", rec.cost},
                       {"adopted", rec.adopted},
                       {"expected_place", rec.expected_place},
                       {"latest_only", rec.latest_only},
                       {"seconds", rec.seconds}});
  }
  j["monitor"] = r.monitor;
  j["replans"] = replans;
  return j;
}

}  // namespace

std::string summary_json(const EpisodeResult& r) {
  nlohmann::json goals = nlohmann::json::array();
  for (const GoalResult& g : r.goals) goals.push_back({{"name", g.name}, {"weight", g.weight}, {"achieved", g.achieved}});
  nlohmann::json violations = nlohmann::json::array();
  for (const Violation& v : r.violations)
    violations.push_back(
        {{"time_s", v.time_s}, {"constraint", v.constraint}, {"robot_room", v.robot_room}, {"human_room", v.human_room}});
  nlohmann::json summary = {{"scenario", r.scenario},
                            {"outcome", std::string(to_string(r.outcome))},
                            {"verdict", verdict(r)},
                            {"simulated_minutes", r.simulated_minutes},
                            {"goals", goals},
                            {"success_degree", r.success_degree},
                            {"planned_value", r.planned_value},
                            {"planned_cost", r.planned_cost},
                            {"robot_cost", r.robot_cost},
                            {"shared_room_minutes", r.shared_room_minutes},
                            {"constraint_violation_seconds", r.constraint_violation_seconds},
                            {"constraint_violations", violations},
                            {"contacts", r.contacts},
                            {"battery", r.battery},
                            {"robot_distance_m", r.robot_distance_m},
                            {"human_distance_m", r.human_distance_m},
                            {"planning_seconds", r.planning_seconds},
                            {"planning_status", r.planning_status ? nlohmann::json(planner::to_string(*r.planning_status))
                                                                  : nlohmann::json(nullptr)},
                            {"planning_budget", r.planning_budget.empty() ? nlohmann::json(nullptr)
                                                                          : nlohmann::json(r.planning_budget)},
                            {"controller", std::string(to_string(r.controller))},
                            {"replans", r.replan_count},
                            {"true_agenda", r.true_agenda},
                            {"policy_nodes_visited", r.policy_nodes_visited},
                            {"seed", r.seed},
                            {"noise", r.noise}};
  summary["recognizer"] = recognition_summary(r);
  // Only runs with faults or a retreat have these keys: every other summary stays as it was.
  if (!r.faults.empty()) {
    nlohmann::json faults = nlohmann::json::array();
    const auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
    for (const FaultOutcome& f : r.faults)
      faults.push_back({{"kind", f.kind},
                        {"target", f.target},
                        {"description", f.description},
                        {"start_minute", opt(f.start_minute)},
                        {"end_minute", opt(f.end_minute)},
                        {"failed_commands", f.failed_commands},
                        {"failed_why", f.failed_why},
                        {"retries", f.retries},
                        {"holds", f.holds},
                        {"human_elsewhere", f.elsewhere},
                        {"unexpected_observations", f.unexpected},
                        {"replans", f.replans},
                        {"said", fault_line(f)}});
    summary["faults"] = faults;
  }
  // Only runs whose first plan is below the best value have it.
  if (!r.planning_why.empty()) summary["planning_why"] = r.planning_why;
  if (r.retreat) {
    summary["retreat"] = {{"from", r.retreat->from}, {"to", r.retreat->to}, {"reason", r.retreat->reason},
                          {"reached", r.retreat->reached}};
    if (!r.retreat->robot.empty()) summary["retreat"]["robot"] = r.retreat->robot;
  }
  return summary.dump(2) + "\n";
}

std::string verdict(const EpisodeResult& r) {
  std::string out;
  if (r.outcome != RunOutcome::success) out = std::string(to_string(r.outcome)) + ": ";
  // A success short of every goal says how far short, in degrees of the best conceivable.
  double best = 0;
  for (const GoalResult& g : r.goals) best += g.weight;
  if (r.outcome == RunOutcome::success && r.success_degree < best - 1e-9) {
    char partial[96];
    std::snprintf(partial, sizeof partial, "partial (%g of %g): ", r.success_degree, best);
    out = partial;
  }
  if (r.retreat) {
    const std::string who = r.retreat->robot.empty() ? std::string() : " (" + r.retreat->robot + ")";
    if (r.outcome == RunOutcome::retreated)
      out = "retreated" + who + " from the " + r.retreat->from + " to the " + r.retreat->to + " (" + r.retreat->reason +
            "): ";
    else
      out += "the retreat" + who + " from the " + r.retreat->from + " to the " + r.retreat->to + " did not get there (" +
             r.retreat->reason + "): ";
  }
  const auto achieved = static_cast<std::size_t>(
      std::count_if(r.goals.begin(), r.goals.end(), [](const GoalResult& g) { return g.achieved; }));
  char text[160];
  if (achieved == r.goals.size()) {
    out += "goals achieved";
  } else if (achieved == 0) {
    out += "no goal achieved";
  } else {
    std::snprintf(text, sizeof text, "%zu of %zu goals achieved (degree %.2f)", achieved, r.goals.size(), r.success_degree);
    out += text;
  }
  if (r.constraint_violation_seconds == 0 && r.shared_room_minutes <= 0) {
    out += ", nothing shared with the human";
  } else {
    std::snprintf(text, sizeof text, ", %.1f minutes shared with the human, constraints violated for %lld s",
                  r.shared_room_minutes, static_cast<long long>(r.constraint_violation_seconds));
    out += text;
  }
  return out;
}

namespace {

/// Simulated time as the time of day ("12:34") when the scenario sets its clock, else as
/// elapsed hours and minutes ("4:34").
std::string when(sim::SimTime ms, std::optional<int> clock) {
  long long minutes = std::max<long long>(0, ms / 60'000);
  char buf[32];
  if (clock) {
    minutes = (minutes + *clock) % (24 * 60);
    std::snprintf(buf, sizeof buf, "%02lld:%02lld", minutes / 60, minutes % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lld:%02lld", minutes / 60, minutes % 60);
  }
  return buf;
}

/// "[human-in = livingroom][]" as "observed human-in = livingroom"; "nothing observed".
std::string observation_words(const std::string& logged) {
  const std::string seen = observed_literals(logged);
  return seen.empty() ? "nothing observed" : "observed " + seen;
}

}  // namespace

std::string observed_literals(const std::string& logged) {
  std::string seen;
  for (std::size_t open = logged.find('['); open != std::string::npos; open = logged.find('[', open + 1)) {
    const std::size_t close = logged.find(']', open);
    if (close == std::string::npos) break;
    if (close > open + 1) seen += (seen.empty() ? "" : "; ") + logged.substr(open + 1, close - open - 1);
  }
  return seen;
}

std::vector<std::string> story(const EpisodeResult& r, const sim::EventLog& log) {
  std::vector<std::string> lines;
  std::vector<const ReplanRecord*> adopted;
  for (const ReplanRecord& rec : r.replans)
    if (rec.adopted) adopted.push_back(&rec);
  std::size_t replans = 0;
  bool after_branch = false;  // a branch line waits for the action it led to
  std::size_t branch_line = 0;
  char text[96];
  for (const sim::Event& e : log.events()) {
    if (e.kind == "replan") {
      std::string line = when(e.time, r.clock_minutes) + " replan (" + e.detail("reason") + ")";
      if (replans < adopted.size()) {
        const ReplanRecord& rec = *adopted[replans];
        // The variants of one agenda (A1@58, A1@63: when its activity under way began) as one.
        std::vector<std::pair<std::string, double>> merged;
        for (const recognition::AgendaProbability& a : rec.agendas) {
          const std::string name = a.name.substr(0, a.name.find('@'));
          const auto same = std::find_if(merged.begin(), merged.end(), [&](const auto& m) { return m.first == name; });
          if (same == merged.end()) merged.emplace_back(name, a.probability);
          else same->second += a.probability;
        }
        std::string agendas;
        for (const auto& [name, p] : merged) {
          std::snprintf(text, sizeof text, "%s%s %.2f", agendas.empty() ? "" : ", ", name.c_str(), p);
          agendas += text;
        }
        line += ": " + agendas;
        if (rec.latest_only) line += " (assuming she lingers)";
        if (rec.expected_place) line += " (her room as the plan expected)";
      }
      ++replans;
      std::snprintf(text, sizeof text, " -> plan %zu, value %.2f", replans + 1, std::strtod(e.detail("value").c_str(), nullptr));
      lines.push_back(line + text);
      branch_line = lines.size() - 1;  // a branch's action follows the last line but fault lines
    } else if (e.kind == "policy-edge" && e.detail("branch") == "true") {
      const std::string observed = e.detail("observed");
      lines.push_back(when(e.time, r.clock_minutes) + " branch " + e.detail("edge") + ": " +
                      (observed.empty() ? observation_words(e.detail("observations"))
                                        : observed + " observed complete (" + e.detail("observations") + ")"));
      after_branch = true;
      branch_line = lines.size() - 1;
    } else if (e.kind == "policy-node" && after_branch) {
      // What the branch made the robot do next: the difference the observation made.
      lines[branch_line] += " -> " + e.detail("action");
      after_branch = false;
    } else if (e.kind == "fault-start" || e.kind == "fault-end") {
      const std::string& kind = e.details.size() > 1 ? e.details[1].second : std::string();  // door, sensor, ...
      lines.push_back(when(e.time, r.clock_minutes) + (e.kind == "fault-start" ? " fault " : " fault over: ") +
                      e.detail("fault") + (kind.empty() ? "" : " " + kind) +
                      (e.kind == "fault-start" ? (e.detail("minutes") == "0" ? std::string(" (for good)") : " (" + e.detail("minutes") + " min)")
                                               : std::string()));
    } else if (e.kind == "controller-retreat") {
      const std::string robot = e.detail("robot").empty() ? std::string() : e.detail("robot") + " ";
      lines.push_back(when(e.time, r.clock_minutes) + " retreat " + robot + e.detail("from") + " -> " + e.detail("to") +
                      ": " + e.detail("reason"));
    } else if (e.kind == "controller-plan-given-up") {
      lines.push_back(when(e.time, r.clock_minutes) + " plan given up: " + e.detail("reason") +
                      "; the robots keep away from her until the horizon");
    } else if (e.kind == "controller-keep-away-start") {
      lines.push_back(when(e.time, r.clock_minutes) +
                      " stranded (no edge for what it saw, no replanner): keeps away from her until the horizon" +
                      (e.detail("place").empty() ? std::string() : ", back to " + e.detail("place") + " once she has gone"));
    } else if (e.kind == "controller-keep-away" || e.kind == "controller-keep-away-back") {
      lines.push_back(when(e.time, r.clock_minutes) + (e.kind == "controller-keep-away" ? " keep away: " : " back: ") +
                      e.detail("action") + " (she is in " + e.detail("human_room") + ")");
    }
  }
  return lines;
}

std::string recognition_line(const EpisodeResult& r) {
  if (!r.recognition) return "";
  const RecognitionScore& s = *r.recognition;
  char line[320];
  std::snprintf(line, sizeof line, "recognizer %s (noise %.2f): activity accuracy %.3f (HMM alone %.3f)",
                std::string(to_string(r.recognizer)).c_str(), r.noise, s.activity_accuracy(), s.hmm_activity_accuracy());
  std::string out = line;
  if (s.identified_minute) {
    std::snprintf(line, sizeof line, ", %s most probable from minute %.0f", r.true_agenda.c_str(), *s.identified_minute);
    out += line;
    if (const auto d = s.delay_minutes()) {
      std::snprintf(line, sizeof line, " (%+.0f min after the agendas part)", *d);
      out += line;
    }
  } else {
    out += ", " + r.true_agenda + " never the most probable at the end";
  }
  if (r.monitor) out += ", " + std::to_string(r.replans.size()) + " replans";
  return out;
}

}  // namespace cohabit::executor
