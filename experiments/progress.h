// A progress bar on stderr for long commands (`cohabit sweep`'s runs, `cohabit run`'s simulated
// minutes): redrawn in place when stderr is a terminal, with the rate and the time left; otherwise
// a line at every tenth, or nothing at all when the command asks for the terminal only.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace cohabit::experiments {

/// How a Progress shows itself.
struct ProgressStyle {
  std::string label = "sweep";  ///< in front of the bar: `sweep [###...] 3/10`
  std::string unit = "runs";    ///< what is counted: `1.2 runs/s`
  bool terminal_only = false;   ///< print nothing when stderr is not a terminal
};

/// The bar; not thread-safe (call under the caller's lock).
class ProgressBar {
 public:
  ProgressBar(std::size_t total, ProgressStyle style = {});
  /// One more done.
  void done_one() { advance_to(done_ + 1); }
  /// `done` of the total are done (at most the total; never backwards).
  void advance_to(std::size_t done);
  /// Ends a terminal bar's line when it stopped short of the total (the command ended early).
  void finish();
  /// Whether the bar is drawn in place (stderr is a terminal).
  [[nodiscard]] bool tty() const { return tty_; }

 private:
  std::size_t total_;
  ProgressStyle style_;
  std::size_t done_ = 0;
  std::size_t printed_ = 0;
  bool tty_;
  bool drawn_ = false;      ///< advance_to() has run: an unchanged count is not drawn again
  bool open_line_ = false;  ///< a terminal bar is drawn and its line not ended
  std::chrono::steady_clock::time_point t0_;
};

/// `m:ss`, or `h:mm:ss` from an hour on.
[[nodiscard]] std::string clock_text(double seconds);

}  // namespace cohabit::experiments
