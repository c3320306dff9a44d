#include "sim/event_log.h"

#include <cstdio>

#include "sim/rng.h"

namespace cohabit::sim {

std::string json_quote(std::string_view value) {
  std::string out;
  out.reserve(value.size() + 2);
  out += '"';
  for (char ch : value) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  out += '"';
  return out;
}

Event& Event::with(std::string key, std::string value) {
  details.emplace_back(std::move(key), std::move(value));
  return *this;
}

Event& Event::with(std::string key, const char* value) {
  return with(std::move(key), std::string(value));
}

Event& Event::with(std::string key, double value) {
  return with(std::move(key), format_number(value));
}

Event& Event::with(std::string key, std::int64_t value) {
  return with(std::move(key), std::to_string(value));
}

Event& Event::with(std::string key, bool value) {
  return with(std::move(key), std::string(value ? "true" : "false"));
}

std::string Event::detail(std::string_view key) const {
  for (const auto& [k, v] : details) {
    if (k == key) return v;
  }
  return {};
}

std::string Event::to_json() const {
  std::string out = "{\"t\":" + std::to_string(time) + ",\"kind\":" + json_quote(kind) +
                    ",\"who\":" + json_quote(who);
  for (const auto& [k, v] : details) {
    out += ',';
    out += json_quote(k);
    out += ':';
    out += json_quote(v);
  }
  out += '}';
  return out;
}

Event& EventLog::record(Event event) {
  events_.push_back(std::move(event));
  return events_.back();
}

Event& EventLog::record(SimTime time, std::string kind, std::string who) {
  Event e;
  e.time = time;
  e.kind = std::move(kind);
  e.who = std::move(who);
  return record(std::move(e));
}

std::vector<Event> EventLog::of_kind(std::string_view kind) const {
  std::vector<Event> out;
  for (const Event& e : events_) {
    if (e.kind == kind) out.push_back(e);
  }
  return out;
}

std::string EventLog::to_jsonl() const {
  std::string out;
  for (const Event& e : events_) {
    out += e.to_json();
    out += '\n';
  }
  return out;
}

void EventLog::write_jsonl(std::ostream& out) const { out << to_jsonl(); }

std::uint64_t EventLog::hash() const { return fnv1a64(to_jsonl()); }

}  // namespace cohabit::sim
