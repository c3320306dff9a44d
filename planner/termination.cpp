#include "planner/termination.h"

#include <algorithm>
#include <cstdio>

namespace cohabit::planner {

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::none: return "none";
    case StopReason::nodes: return "node budget";
    case StopReason::bytes: return "memory budget";
    case StopReason::seconds: return "time budget";
    case StopReason::cancelled: return "cancelled";
  }
  return "?";
}

Termination Termination::nodes(std::uint64_t n) {
  Termination t;
  t.max_nodes = n;
  return t;
}

Termination Termination::seconds(double s) {
  Termination t;
  t.max_seconds = s;
  return t;
}

Termination operator|(Termination a, const Termination& b) {
  a.max_nodes = std::min(a.max_nodes, b.max_nodes);
  a.max_bytes = std::min(a.max_bytes, b.max_bytes);
  a.max_seconds = std::min(a.max_seconds, b.max_seconds);
  if (a.cancel == nullptr) a.cancel = b.cancel;
  return a;
}

StopReason Termination::costly_reached(std::size_t bytes, double seconds) const {
  if (bytes >= max_bytes) return StopReason::bytes;
  if (seconds >= max_seconds) return StopReason::seconds;
  // Relaxed: the flag carries no data, and a late sighting only costs a few more steps.
  if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) return StopReason::cancelled;
  return StopReason::none;
}

std::string describe(StopReason r, const Termination& t) {
  char text[96];
  switch (r) {
    case StopReason::none: return "";
    case StopReason::nodes:
      std::snprintf(text, sizeof text, "the node budget (%llu belief situations)",
                    static_cast<unsigned long long>(t.max_nodes));
      return text;
    case StopReason::bytes:
      if (t.max_bytes >= std::size_t{1} << 30)
        std::snprintf(text, sizeof text, "the memory budget (%.1f GiB)", static_cast<double>(t.max_bytes) / (1024.0 * 1024.0 * 1024.0));
      else
        std::snprintf(text, sizeof text, "the memory budget (%.1f MiB)", static_cast<double>(t.max_bytes) / (1024.0 * 1024.0));
      return text;
    case StopReason::seconds:
      std::snprintf(text, sizeof text, "the time budget (%g s)", t.max_seconds);
      return text;
    case StopReason::cancelled: return "cancelled";
  }
  return "";
}

}  // namespace cohabit::planner
