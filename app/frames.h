// The pictures of `cohabit run`: a frame of the home every so often, the page that flips
// through them, the video, and what each frame shows.
//
// Flow: cmd_run parses the options (parse_duration(), parse_size(); bad ones exit 2 before
// anything runs), builds a FrameRecorder once the scenario is known to be good, and calls
// capture_due() after every slice of simulated time. When the clock has reached the next
// multiple of the frame interval the recorder builds a render::Scene from the HomeSim and the
// policy controller (scene_of()), draws it and writes DIR/frames/NNNNNN.png (the frame index,
// six digits) through a temporary name and a rename. finish() writes DIR/frames/index.html; the
// video (when asked and ffmpeg is installed) is encoded by cmd_run from the frames in place.
// render/ never sees the simulation itself: the Scene is a copy of what is to be drawn.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "executor/robot_controller.h"
#include "executor/recognition_run.h"
#include "planner/policy.h"
#include "planner/search.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "sim/home_sim.h"

namespace cohabit::app {

/// What `cohabit run` draws besides the timeline.
struct FrameOptions {
  bool enabled = true;                                ///< false: --no-frames
  sim::SimTime every_ms = 60'000;                     ///< --frames-every (default 1m)
  int width = render::kDefaultFrameWidth;             ///< --size W
  int height = render::kDefaultFrameHeight;           ///< --size H
  std::string video;                                  ///< --video FILE ("" : none)
  int fps = 10;                                       ///< --fps, frames per second of the video
};

/// Milliseconds of a duration written like "30s", "1m", "5m", "1h" or "1m30s" (whole seconds,
/// at least one), or nullopt with `why` set.
[[nodiscard]] std::optional<sim::SimTime> parse_duration(std::string_view text, std::string* why = nullptr);

/// Width and height of "WxH" (each 64 .. render::kMaxImageSide pixels), or nullopt with `why`.
[[nodiscard]] std::optional<std::pair<int, int>> parse_size(std::string_view text, std::string* why = nullptr);

/// What the frames of a run show besides the home and the controller: the title and what the
/// recognizer believes.
struct SceneSource {
  std::string title;                                       ///< the scenario's name
  const executor::RecognitionRun* recognition = nullptr;  ///< null: the run has no recognizer
};

/// The Scene of `sim` now, with what the controller does (its policy node, if any) in the panel.
[[nodiscard]] render::Scene scene_of(sim::HomeSim& sim, const executor::RobotController& controller,
                                     const SceneSource& source);

/// One frame written.
struct FrameFile {
  std::string name;       ///< "000123.png"
  sim::SimTime time_ms;   ///< the simulated time it shows
};

/// The self-contained page that flips through `frames` (in DIR/frames/, next to it): play and
/// pause, a slider, previous and next, the arrow keys; the run's timeline.png below with a
/// playhead at the frame's time, clicked to go to a time. `timeline` is the layout timeline.png
/// was drawn with (its minute -> pixel mapping).
[[nodiscard]] std::string frames_index_html(const std::string& title, const std::vector<FrameFile>& frames,
                                            const FrameOptions& options, const render::TimelineLayout& timeline);

/// How making the video went.
struct VideoResult {
  bool made = false;     ///< the file is there
  std::string message;   ///< why not (for a warning), or "" when made
};

/// Encodes DIR/frames/%06d.png into `out` (H.264 in MP4, `fps` frames a second) with ffmpeg,
/// through a temporary file and a rename. Not made, with a message naming what is missing, when
/// ffmpeg is not on PATH or fails.
[[nodiscard]] VideoResult encode_video(const std::string& frames_dir, int fps, const std::string& out);

/// Draws and writes the frames of one run.
class FrameRecorder {
 public:
  /// Frames of `options` into `out_dir`/frames/ (created; earlier NNNNNN.png files there are
  /// removed so the folder holds this run's frames only), drawn by `renderer`.
  FrameRecorder(const FrameOptions& options, const std::string& out_dir, render::Renderer& renderer,
                SceneSource source);

  /// Draws and writes a frame if the clock has reached the next frame time. Returns false
  /// (and stops recording) if a file cannot be written.
  bool capture_due(sim::HomeSim& sim, const executor::RobotController& controller);

  /// Writes index.html (if any frame was taken) for the run whose timeline.png shows
  /// `timeline`. False if it cannot be written. The video is made by the caller
  /// (encode_video()) once the run's folder is in place.
  bool finish(const render::Timeline& timeline);

  /// The frames written, in order.
  [[nodiscard]] const std::vector<FrameFile>& frames() const noexcept { return frames_; }
  /// The folder of the frames.
  [[nodiscard]] const std::string& frames_dir() const noexcept { return dir_; }
  /// Milliseconds spent drawing, and encoding and writing, so far.
  [[nodiscard]] std::pair<double, double> timings_ms() const noexcept { return {draw_ms_, encode_ms_}; }

 private:
  FrameOptions options_;
  std::string dir_;
  render::Renderer& renderer_;
  SceneSource source_;
  render::Image image_;  // reused from frame to frame
  sim::SimTime next_ms_ = 0;
  bool failed_ = false;
  std::vector<FrameFile> frames_;
  double draw_ms_ = 0.0;
  double encode_ms_ = 0.0;
};

}  // namespace cohabit::app
