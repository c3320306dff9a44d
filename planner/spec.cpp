#include "planner/spec.h"

#include <algorithm>
#include <tuple>

namespace cohabit::planner {

void Diagnostics::sort() {
  std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.loc.file, a.loc.line, a.loc.col) < std::tie(b.loc.file, b.loc.line, b.loc.col);
  });
  items_.erase(std::unique(items_.begin(), items_.end(),
                           [](const Diagnostic& a, const Diagnostic& b) {
                             return a.loc.file == b.loc.file && a.loc.line == b.loc.line &&
                                    a.loc.col == b.loc.col && a.message == b.message;
                           }),
               items_.end());
}

std::string Diagnostics::format() const {
  std::string out;
  for (const Diagnostic& d : items_) {
    out += d.loc.file.empty() ? std::string("<input>") : d.loc.file;
    if (d.loc.line > 0) {
      out += ":" + std::to_string(d.loc.line);
      if (d.loc.col > 0) out += ":" + std::to_string(d.loc.col);
    }
    out += ": error: " + d.message + "\n";
  }
  if (stop_) {
    out += stop_->loc.file.empty() ? std::string("<input>") : stop_->loc.file;
    if (stop_->loc.line > 0) out += ":" + std::to_string(stop_->loc.line) + ":" + std::to_string(stop_->loc.col);
    out += ": budget ran out: " + stop_->budget + (stop_->what.empty() ? "" : " while " + stop_->what) + "\n";
  }
  return out;
}

}  // namespace cohabit::planner
