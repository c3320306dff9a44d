// An episode's result in the forms people read: summary.json and the lines `cohabit run` prints.
//
// Both are made from the EpisodeResult alone (executor/episode.h), so that a sweep can write
// the summary of an episode it ran in-process exactly as `cohabit run` writes it.
#pragma once

#include <string>
#include <vector>

#include "sim/event_log.h"

#include "executor/episode.h"

namespace cohabit::executor {

/// summary.json (2-space indented, ending with a newline; docs/simulator.md lists its fields).
[[nodiscard]] std::string summary_json(const EpisodeResult& result);

/// How it went, in words, never a bare "success": the goals ("goals achieved", "3 of 5 goals
/// achieved (degree 0.60)"), then the human ("nothing shared with the human", "34.0 minutes
/// shared with the human, constraints violated for 2040 s"); led by the outcome when the
/// controller did not end in success ("unexpected-observation: ...").
[[nodiscard]] std::string verdict(const EpisodeResult& result);

/// What the robot decided along the way, a line each, in time order: every replan with its
/// reason and what it assumed ("09:36 replan (decision): A1 0.97, A2 0.03 -> plan 2, value
/// 1.00"), and every branch taken with the action it led to ("10:34 branch b: relax observed
/// complete ([tv-on = false][]) -> robot-move(livingroom)", or "nothing observed"), from the
/// run's log. Times of day when the scenario sets its clock (HH:MM), else elapsed (H:MM).
[[nodiscard]] std::vector<std::string> story(const EpisodeResult& result, const sim::EventLog& log);

/// The non-empty observations of a sequence as the log writes it ("[human-in = livingroom][]"),
/// joined by "; " ("human-in = livingroom"); "" when every one is empty.
[[nodiscard]] std::string observed_literals(const std::string& logged);

/// The line about the recognizer ("recognizer hmm (noise 0.00): activity accuracy ..."); "" when
/// the episode had none.
[[nodiscard]] std::string recognition_line(const EpisodeResult& result);

}  // namespace cohabit::executor
