// The printed parts of `cohabit recognize kasteren` that set our figures beside the published
// ones (recognition/kasteren_published.h): the offline/online comparison, the per-class recall
// beside the paper's Table 2, and confusion matrices. Printing only; the measuring is in
// recognition/.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "recognition/kasteren.h"

namespace cohabit::app {

/// One of our models measured both ways: offline (Viterbi) and online (forward filtering).
struct OfflineOnline {
  std::string label;
  const recognition::kasteren::Evaluation* offline = nullptr;  ///< may be null (not measured)
  const recognition::kasteren::Evaluation* online = nullptr;   ///< may be null
};

/// "94.5%" style, 5 wide.
[[nodiscard]] std::string percent(double fraction);
/// Pads `s` to `width` (on the left when `right`).
[[nodiscard]] std::string pad(const std::string& s, std::size_t width, bool right = false);

/// The published HMM and CRF (change point + last) and each of `ours`, offline and online side by
/// side, then how the best of ours stands against the published HMM on each of the four figures.
void print_published_comparison(std::ostream& out, const std::vector<OfflineOnline>& ours);

/// Per-class recall: the paper's Table 2 (HMM, offline), then each of `ours` offline and online.
void print_recall_table(std::ostream& out, const std::vector<OfflineOnline>& ours);

/// The confusion matrix with class names, per-class recall and the two figures under it.
void print_confusion(std::ostream& out, const recognition::kasteren::Evaluation& ev, const std::string& title);

}  // namespace cohabit::app
