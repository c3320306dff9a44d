#include "app/frames.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <regex>

#include "experiments/file_io.h"
#include "app/process.h"
#include "app/run_timeline.h"
#include "render/frame_layout.h"
#include "render/png.h"

namespace cohabit::app {

namespace {

/// The longest frame interval: a week, the longest run (executor::kMaxUntilMinutes).
constexpr sim::SimTime kMaxFrameIntervalMs = 7LL * 24 * 3'600'000;

/// Robot `name`'s part of a controller's action for several robots, "v1: robot-move(v1,r2);
/// v2: robot-wait(v2)" (executor::JointController::view()): "robot-wait(v2)" for "v2"; nullopt
/// when the text has no part for it (one robot, or the outcome once the run is over).
std::optional<std::string> part_of(const std::string& action, const std::string& name) {
  const std::string head = name + ": ";
  for (std::size_t at = 0; at <= action.size();) {
    const std::size_t end = std::min(action.find("; ", at), action.size());
    if (action.compare(at, head.size(), head) == 0 && at + head.size() <= end)
      return action.substr(at + head.size(), end - at - head.size());
    at = end + 2;
  }
  return std::nullopt;
}

}  // namespace

std::optional<sim::SimTime> parse_duration(std::string_view text, std::string* why) {
  const auto fail = [&](const std::string& message) -> std::optional<sim::SimTime> {
    if (why != nullptr) *why = message;
    return std::nullopt;
  };
  const std::string hint = "write a duration like 30s, 1m, 5m, 1h or 1m30s";
  if (text.empty()) return fail("empty duration; " + hint);
  sim::SimTime total = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    std::int64_t n = 0;
    const auto [end, ec] = std::from_chars(text.data() + i, text.data() + text.size(), n);
    if (ec != std::errc() || n < 0) return fail("'" + std::string(text) + "' is not a duration; " + hint);
    i = static_cast<std::size_t>(end - text.data());
    if (i >= text.size()) return fail("'" + std::string(text) + "' has no unit; " + hint);
    std::int64_t unit = 0;
    switch (text[i]) {
      case 'h': unit = 3'600'000; break;
      case 'm': unit = 60'000; break;
      case 's': unit = 1'000; break;
      case '.': return fail("'" + std::string(text) + "' is not a duration (whole numbers only); " + hint);
      default: return fail("'" + std::string(text) + "' has an unknown unit '" + text[i] + "'; " + hint);
    }
    ++i;
    if (n > 10'000'000) return fail("'" + std::string(text) + "' is too long; " + hint);
    total += n * unit;
    // Checked as it grows, so that no number of parts can overflow: no frame is more than a run apart.
    if (total > kMaxFrameIntervalMs) return fail("'" + std::string(text) + "' is longer than a week; " + hint);
  }
  if (total < 1000) return fail("'" + std::string(text) + "' is shorter than one second; " + hint);
  return total;
}

std::optional<std::pair<int, int>> parse_size(std::string_view text, std::string* why) {
  const std::string s(text);
  std::smatch m;
  const auto fail = [&](const std::string& message) -> std::optional<std::pair<int, int>> {
    if (why != nullptr) *why = message;
    return std::nullopt;
  };
  static const std::regex kSize("([0-9]{1,5})[xX]([0-9]{1,5})");
  if (!std::regex_match(s, m, kSize)) return fail("'" + s + "' is not a size; write WIDTHxHEIGHT in pixels, e.g. 960x640");
  const int w = std::stoi(m[1].str()), h = std::stoi(m[2].str());
  if (w < 64 || h < 64 || w > render::kMaxImageSide || h > render::kMaxImageSide)
    return fail("'" + s + "': each side must be 64.." + std::to_string(render::kMaxImageSide) + " pixels, e.g. 960x640");
  return std::pair{w, h};
}

render::Scene scene_of(sim::HomeSim& sim, const executor::RobotController& controller, const SceneSource& source) {
  render::Scene scene;
  const sim::FloorPlan& plan = sim.plan();
  scene.plan = &plan;
  scene.title = source.title;
  scene.clock_ms = sim.now();
  scene.dirt = sim.state().dirt;
  scene.appliances_on = sim.state().appliances_on;
  if (plan.dock) scene.dock = plan.dock->position;
  sim::World& world = sim.world();

  const executor::ControllerView view = controller.view();
  const std::string& node_text = view.node;
  const std::string& action = view.action;
  scene.robot = {world.position(sim::Agent::robot), world.heading(sim::Agent::robot), world.radius(sim::Agent::robot),
                 action, sim.battery()};
  // The other robots. Each shows its part of the controller's action when the controller
  // speaks for every robot ("v1: ...; v2: ..."), else the command its simulated robot runs
  // ("" while idle, drawn "idle"). Names tell several robots apart on the map and in the panel;
  // one robot needs none.
  if (sim.robot_count() > 1) {
    scene.robot.name = sim.robot(0).name();
    if (const auto part = part_of(action, scene.robot.name)) scene.robot.action = *part;
  }
  for (std::size_t k = 1; k < sim.robot_count(); ++k) {
    const sim::Agent agent = sim::Agent::robot_number(k);
    sim::Robot& robot = sim.robot(k);
    scene.more_robots.push_back({world.position(agent), world.heading(agent), world.radius(agent),
                                 part_of(action, robot.name()).value_or(robot.command()), sim.state().battery_of(k),
                                 robot.name()});
  }

  const sim::Human& human = sim.human();
  std::string activity;
  if (human.done()) {
    activity = "agenda done";
  } else if (human.current() < human.agenda().size()) {
    activity = human.agenda()[human.current()].name;
    // A go(...) activity is the walk itself; any other is walked to first.
    if (!human.performing() && activity.rfind("go(", 0) != 0) activity += " (on the way)";
  }
  scene.human = {world.position(sim::Agent::human), world.radius(sim::Agent::human), activity};

  // The sensors as they report (noisy, late), which is what the recognizer sees.
  const sim::Sensors& sensors = sim.sensors();
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    const int k = static_cast<int>(i);
    scene.sensors.push_back({sensors.defs()[i].name, std::string(sim::to_string(sensors.defs()[i].kind)),
                             sensors.position(k), sensors.reported(k)});
  }
  if (source.recognition != nullptr && !source.recognition->agendas().empty()) {
    for (const recognition::AgendaProbability& a : source.recognition->agendas())
      scene.panel.agendas.emplace_back(a.name, a.probability);
    std::stable_sort(scene.panel.agendas.begin(), scene.panel.agendas.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    scene.panel.extra_lines.push_back("recognized: " + source.recognition->activity() +
                                      (source.recognition->place().empty() ? "" : " in " + source.recognition->place()));
  } else {
    scene.panel.recognizer_status = source.recognition != nullptr ? "recognizer starting" : "no recognizer";
  }
  scene.panel.policy_node = node_text;
  scene.panel.extra_lines.push_back("run: " + std::string(executor::to_string(controller.outcome())));
  scene.panel.extra_lines.push_back((node_text.empty() ? "commands: " : "policy nodes visited: ") +
                                    std::to_string(view.decisions));
  // The last time the policy branched on what the robot observed, from the event log.
  const auto& events = sim.log().events();
  for (auto it = events.rbegin(); it != events.rend(); ++it) {
    if (it->kind != "policy-edge" || it->detail("branch") != "true") continue;
    const std::string node = it->detail("node");
    // The branch's letter (a, b, ... as the paper names them) and, when the planner knows it,
    // which of the human's activities was observed complete.
    const std::string observed = it->detail("observed");
    scene.panel.extra_lines.push_back("branch " + it->detail("edge") + " at " + render::clock_text(it->time) + " (node " +
                                      node + "): " +
                                      (observed.empty() ? "observed " + observation_text(it->detail("observations"))
                                                        : observed + " observed complete"));
    break;
  }
  return scene;
}

FrameRecorder::FrameRecorder(const FrameOptions& options, const std::string& out_dir, render::Renderer& renderer,
                             SceneSource source)
    : options_(options),
      dir_((std::filesystem::path(out_dir) / "frames").string()),
      renderer_(renderer),
      source_(std::move(source)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) {
    failed_ = true;
    return;
  }
  // Frames of an earlier run into the same folder would be mistaken for this run's.
  static const std::regex kFrame("[0-9]{6}\\.png");
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec))
    if (std::regex_match(entry.path().filename().string(), kFrame)) std::filesystem::remove(entry.path(), ec);
}

bool FrameRecorder::capture_due(sim::HomeSim& sim, const executor::RobotController& controller) {
  if (failed_) return false;
  if (sim.now() < next_ms_) return true;
  const auto t0 = std::chrono::steady_clock::now();
  renderer_.draw_frame(scene_of(sim, controller, source_), options_.width, options_.height, image_);
  const auto t1 = std::chrono::steady_clock::now();
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.png", frames_.size());
  if (!experiments::write_file_atomically((std::filesystem::path(dir_) / name).string(), render::encode_png(image_))) {
    failed_ = true;
    return false;
  }
  const auto t2 = std::chrono::steady_clock::now();
  draw_ms_ += std::chrono::duration<double, std::milli>(t1 - t0).count();
  encode_ms_ += std::chrono::duration<double, std::milli>(t2 - t1).count();
  frames_.push_back({name, sim.now()});
  // The next multiple of the interval after now (a slice may have overshot one).
  next_ms_ = (sim.now() / options_.every_ms + 1) * options_.every_ms;
  return true;
}

bool FrameRecorder::finish(const render::Timeline& timeline) {
  if (failed_) return false;
  if (!frames_.empty() &&
      !experiments::write_file_atomically((std::filesystem::path(dir_) / "index.html").string(),
                             frames_index_html(source_.title, frames_, options_, renderer_.timeline_layout(timeline))))
    return false;
  return true;
}

VideoResult encode_video(const std::string& frames_dir, int fps, const std::string& out) {
  const auto ffmpeg = find_on_path("ffmpeg");
  if (!ffmpeg)
    return {false, "no video: ffmpeg is not on PATH (Debian: apt-get install ffmpeg); the frames are in " + frames_dir};
  // ffmpeg writes a temporary file that is renamed when complete; its name does not end in
  // .mp4, so the container is named explicitly.
  const std::string tmp = out + ".tmp";
  const ProcessResult r = run_process({*ffmpeg, "-nostdin", "-y", "-loglevel", "error", "-framerate",
                                       std::to_string(fps), "-i", (std::filesystem::path(frames_dir) / "%06d.png").string(),
                                       // H.264 in yuv420p needs even sides.
                                       "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                       "-f", "mp4", tmp});
  std::error_code ec;
  if (!r.ok()) {
    std::filesystem::remove(tmp, ec);
    std::string text = r.error_text;
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return {false, "no video: ffmpeg failed (exit " + std::to_string(r.exit_code) + ")" + (text.empty() ? "" : ": " + text)};
  }
  std::filesystem::rename(tmp, out, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return {false, "no video: cannot write " + out};
  }
  return {true, ""};
}

}  // namespace cohabit::app
