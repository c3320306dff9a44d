#include "executor/fault_report.h"

#include <cstdio>

namespace cohabit::executor {

namespace {

double minutes(sim::SimTime ms) { return static_cast<double>(ms) / 60'000.0; }

/// "H:MM" of elapsed simulated time.
std::string clock_text(double minute) {
  const auto m = static_cast<long long>(minute);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lld:%02lld", m / 60, m % 60);
  return buf;
}

/// "1 retry" / "3 retries".
std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

std::vector<FaultOutcome> fault_outcomes(const sim::HomeSim& home) {
  std::vector<FaultOutcome> out;
  const sim::Faults& faults = home.faults();
  const std::vector<sim::Event>& events = home.log().events();
  for (std::size_t i = 0; i < faults.defs().size(); ++i) {
    const sim::FaultDef& def = faults.defs()[i];
    const sim::FaultRecord& rec = faults.records()[i];
    FaultOutcome f;
    f.kind = std::string(sim::to_string(def.kind));
    f.target = def.kind == sim::FaultKind::human_lingers && !rec.detail.empty() ? rec.detail : def.target;
    f.description = sim::describe(def);
    if (rec.started_ms >= 0) f.start_minute = minutes(rec.started_ms);
    if (rec.ended_ms >= 0) f.end_minute = minutes(rec.ended_ms);
    if (rec.started_ms >= 0) {
      const sim::SimTime until = rec.ended_ms >= 0 ? rec.ended_ms : home.now();
      for (const sim::Event& e : events) {
        if (e.time < rec.started_ms || e.time > until) continue;
        if (e.kind == "controller-command-failed") {
          ++f.failed_commands;
          const std::string why = e.detail("why");
          if (f.failed_why.find(why) == std::string::npos) f.failed_why += (f.failed_why.empty() ? "" : "; ") + why;
        }
        f.retries += e.kind == "controller-retry";
        f.holds += e.kind == "controller-hold";
        f.replans += e.kind == "replan";
        f.elsewhere += e.kind == "human-elsewhere";
        f.unexpected += e.kind == "unexpected-observation";
      }
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::string fault_line(const FaultOutcome& f) {
  std::string line = f.description + ": ";
  if (!f.start_minute) return line + "never took effect within the run";
  line += "in force " + clock_text(*f.start_minute) + "-" + (f.end_minute ? clock_text(*f.end_minute) : "end");
  std::vector<std::string> parts;
  if (f.failed_commands > 0) parts.push_back(count(f.failed_commands, "command failed", "commands failed") + " (" + f.failed_why + ")");
  if (f.retries > 0) parts.push_back(count(f.retries, "retry", "retries"));
  if (f.holds > 0) parts.push_back(count(f.holds, "hold", "holds"));
  if (f.elsewhere > 0) parts.push_back(count(f.elsewhere, "time the human was found off the plan", "times the human was found off the plan"));
  if (f.unexpected > 0) parts.push_back(count(f.unexpected, "unexpected observation", "unexpected observations"));
  if (f.replans > 0) parts.push_back(count(f.replans, "replan", "replans"));
  if (parts.empty()) return line + "; the robot noticed nothing and went on";
  for (const std::string& p : parts) line += "; " + p;
  return line;
}

}  // namespace cohabit::executor
