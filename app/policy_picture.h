// Pictures of policies: a policy's graph as Graphviz DOT, laid out by `dot` into SVG or PNG, like
// the paper's Figure 8: one box per action (a run of the same action joined by unobserved edges is
// one box), branch edges labelled in the human's terms ("relax ended, p=0.600" above the literals
// seen), and, for a run, the executed path drawn dark and thick with the rest faded.
//
// Graphviz is a run-time tool here, not a build dependency: when `dot` is not installed the
// picture cannot be made, so the DOT text is written next to the requested file instead
// (`policy.svg` -> `policy.dot`) and the message says so; the caller prints it and carries on.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "planner/policy.h"
#include "planner/search.h"

namespace cohabit::app {

/// What to draw beyond the policy itself.
struct PictureOptions {
  /// The policy node ids a run visited, in order (repeats allowed). Non-empty: these nodes and
  /// the edges between consecutive visits are drawn dark and thick (SVG class `executed`), every
  /// other node and edge faded. Empty: the plain policy.
  std::vector<std::int32_t> executed;
};

/// The DOT text of `policy` (a policy `search` implies, see planner::extract_policy).
[[nodiscard]] std::string policy_dot(const planner::Policy& policy, const planner::Search& search,
                                     const PictureOptions& options = {});

/// What write_policy_picture() did.
struct PictureResult {
  bool ok = false;       ///< the picture (or, without Graphviz, the DOT fallback) was written
  bool fallback = false;  ///< Graphviz is missing: `written` is the DOT file
  std::string written;    ///< the file written
  std::string message;    ///< for the user: why it failed, or what was written instead
};

/// Lays out `dot_text` with Graphviz into `path` in `format` ("svg" or "png"). The file appears
/// only complete (written to a temporary name, then renamed).
PictureResult write_policy_picture(const std::string& dot_text, const std::string& path, const std::string& format);

/// policy_dot() with `options` laid out into the SVG file `path`: a run's policy with its
/// executed path highlighted.
PictureResult write_policy_svg(const planner::Policy& policy, const planner::Search& search,
                               const PictureOptions& options, const std::string& path);

}  // namespace cohabit::app
