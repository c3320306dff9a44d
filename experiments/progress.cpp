#include "experiments/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace cohabit::experiments {

std::string clock_text(double seconds) {
  const auto s = static_cast<long long>(std::max(0.0, seconds) + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
  return buf;
}

ProgressBar::ProgressBar(std::size_t total, ProgressStyle style)
    : total_(total), style_(std::move(style)), tty_(::isatty(2) == 1), t0_(std::chrono::steady_clock::now()) {}

void ProgressBar::advance_to(std::size_t done) {
  done = std::min(std::max(done, done_), total_);
  if (done == done_ && drawn_) return;
  done_ = done;
  drawn_ = true;
  if (!tty_ && style_.terminal_only) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0;
  char line[256];
  if (tty_) {
    const std::size_t width = 30;
    const std::size_t filled = total_ ? width * done_ / total_ : width;
    std::snprintf(line, sizeof line, "\r%s [%s%s] %zu/%zu  %.1f %s/s  ETA %s ", style_.label.c_str(),
                  std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done_, total_, rate,
                  style_.unit.c_str(), clock_text(eta).c_str());
    std::cerr << line << (done_ == total_ ? "\n" : "") << std::flush;
    open_line_ = done_ != total_;
  } else {
    const std::size_t tenth = total_ ? 10 * done_ / total_ : 10;
    if (tenth > printed_ || done_ == total_) {
      printed_ = tenth;
      std::snprintf(line, sizeof line, "%s: %zu/%zu %s (%zu %%), %.1f %s/s, ETA %s\n", style_.label.c_str(), done_,
                    total_, style_.unit.c_str(), total_ ? 100 * done_ / total_ : 100, rate, style_.unit.c_str(),
                    clock_text(eta).c_str());
      std::cerr << line << std::flush;
    }
  }
}

void ProgressBar::finish() {
  if (open_line_) std::cerr << "\n" << std::flush;
  open_line_ = false;
}

}  // namespace cohabit::experiments
