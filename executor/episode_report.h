// An episode's result in the forms people read: summary.json and the lines `cohabit run` prints.
//
// Both are made from the EpisodeResult alone (executor/episode.h), so that a sweep can write
// the summary of an episode it ran in-process exactly as `cohabit run` writes it.
#pragma once

#include <string>

#include "executor/episode.h"

namespace cohabit::executor {

/// summary.json (2-space indented, ending with a newline; docs/simulator.md lists its fields).
[[nodiscard]] std::string summary_json(const EpisodeResult& result);

/// The line about the recognizer ("recognizer hmm (noise 0.00): activity accuracy ..."); "" when
/// the episode had none.
[[nodiscard]] std::string recognition_line(const EpisodeResult& result);

}  // namespace cohabit::executor
