// `cohabit run SCENARIO --out DIR`: plan the scenario's problem, live it out in the simulated home
// with the true agenda, and write what happened (events.jsonl), how it went (summary.json), a
// picture of the home every so often (frames/, app/frames.h) and the run's timeline
// (timeline.png, app/run_timeline.h).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <tuple>

#include "app/budgets.h"
#include "app/cli_numbers.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "experiments/file_io.h"
#include "experiments/progress.h"
#include "app/frames.h"
#include "app/output_folder.h"
#include "app/loader/home_loader.h"
#include "app/loader/scenario_loader.h"
#include "app/loader/yaml_loader.h"
#include "app/policy_picture.h"
#include "app/run_timeline.h"
#include "app/runnable_scenario.h"
#include "executor/episode.h"
#include "executor/episode_report.h"
#include "planner/grounding.h"
#include "sim/motion.h"
#include "render/png.h"
#include "render/renderer.h"

namespace cohabit::app {

namespace {

struct RunArgs {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::optional<double> until;
  std::optional<double> noise;        ///< --noise: the sensors' noise knob
  std::string agenda;                 ///< --agenda: what the human really does ("" : the scenario's)
  std::optional<double> sigma;        ///< --sigma: normal activity durations with this relative spread
  std::string recognizer;             ///< --recognizer: "" (the scenario's), oracle or hmm
  bool no_monitor = false;            ///< --no-monitor
  std::string controller = "human-aware";  ///< --controller
  std::uint64_t max_nodes = 0;        ///< --max-nodes (0: none)
  double max_seconds = 0;             ///< --max-seconds (0: none)
  double max_memory_mb = 0;           ///< --max-memory (0: the default ceiling)
  FrameOptions frames;
};

int bad(planner::Diagnostics& diags) {
  return report_load_failure("cohabit run", diags);
}


/// DIR/policy.svg: the policy followed at the end, its executed path drawn darker as the paper's
/// Figure 8 draws it; after replans also DIR/policy-first.svg, the first policy and its path.
/// Without Graphviz the DOT text is written instead, with a warning (the run is fine). Returns the
/// lines to print once the folder is in place (`policy: DIR/policy.svg`).
std::vector<std::string> write_run_policies(const executor::Episode& episode, const std::filesystem::path& dir,
                                            const std::filesystem::path& final_dir) {
  std::vector<std::string> lines;
  const executor::PolicyController* controller = episode.policy_controller();
  if (controller == nullptr || controller->visits().empty()) return lines;
  const auto draw = [&](const planner::Policy& policy, const planner::Search& search, std::size_t plan,
                        const std::string& name) {
    PictureOptions options;
    for (const executor::Visit& v : controller->visits())
      if (v.plan == plan) options.executed.push_back(v.node);
    const PictureResult pic = write_policy_svg(policy, search, options, (dir / name).string());
    if (!pic.ok || pic.fallback) {
      // Named where the file will be, not where it is written.
      std::cerr << "cohabit run: warning: " << renamed_in(pic.message, dir.string(), final_dir.string()) << '\n';
    }
    else lines.push_back("policy: " + (final_dir / name).string());
  };
  // Only the first plan and the current one are kept (the monitor frees those in between).
  const std::size_t last = controller->visits().back().plan;
  draw(controller->policy(), controller->search(), last, "policy.svg");
  if (last != 0) draw(controller->first_policy(), controller->first_search(), 0, "policy-first.svg");
  return lines;
}

int run_scenario(const RunArgs& args) {
  const planner::Termination budget = command_budget(args.max_nodes, args.max_seconds, args.max_memory_mb);
  planner::Diagnostics diags;
  auto loaded = load_runnable_scenario(args.scenario, diags, budget);
  if (!loaded) return bad(diags);
  executor::EpisodeOptions options;
  options.controller = *executor::controller_from_string(args.controller);  // checked by the parser
  if (args.no_monitor && options.controller == executor::ControllerKind::human_aware)
    options.controller = executor::ControllerKind::no_monitor;
  options.seed = args.seed;
  options.noise = args.noise;
  options.true_agenda = args.agenda;
  options.sigma = args.sigma;
  if (args.recognizer == "hmm") options.recognizer = executor::RecognizerConfig::Kind::hmm;
  if (args.recognizer == "oracle") options.recognizer = executor::RecognizerConfig::Kind::oracle;
  if (args.no_monitor) options.monitor = false;
  options.until_minutes = args.until;
  options.budget = remaining_budget(budget, loaded->scenario.problem.bytes_estimate(), 0);
  const planner::Problem& problem = loaded->scenario.problem;
  if (!args.agenda.empty() &&
      std::none_of(problem.agendas.begin(), problem.agendas.end(),
                   [&](const planner::Agenda& a) { return a.name == args.agenda; })) {
    std::string names;
    for (const planner::Agenda& a : problem.agendas) names += (names.empty() ? "" : ", ") + a.name;
    std::cerr << "cohabit run: error: --agenda " << args.agenda << ": the problem " << loaded->problem_path
              << " has no such agenda (it has " << names << ")\n";
    return kExitBadInput;
  }

  const executor::Scenario& run = loaded->scenario;
  std::unique_ptr<executor::Episode> episode;
  try {
    episode = std::make_unique<executor::Episode>(run, options);
  } catch (const executor::EpisodeError& e) {
    diags.error(e.where() == executor::EpisodeError::Where::agenda ? loaded->agenda_loc : loaded->loc, e.what());
    return bad(diags);
  }

  // The renderer is made before the run, so that a machine without OSMesa fails before anything
  // is written; it draws the timeline even with --no-frames.
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = std::make_unique<render::Renderer>();
  } catch (const render::RenderError& e) {
    std::cerr << "cohabit run: error: cannot draw pictures: " << e.what() << '\n';
    return kExitInternalError;
  }
  // Everything is written into a staging folder beside --out and put in its place when complete
  // (app/output_folder.h): a failed or killed run never leaves a folder mixing two runs.
  OutputProblem refused;
  std::optional<StagedFolder> staged = StagedFolder::open(args.out, "run", refused);
  if (!staged) {
    std::cerr << (refused.bad_input ? "cohabit run: error: --out " : "") << refused.message << '\n';
    return refused.bad_input ? kExitBadInput : kExitOutputError;
  }
  const std::filesystem::path dir = staged->path();
  const std::filesystem::path final_dir(args.out);
  const SceneSource source{run.name, episode->recognition()};
  std::optional<FrameRecorder> frames;
  if (args.frames.enabled) frames.emplace(args.frames, dir.string(), *renderer, source);
  // A frame is taken whenever the clock reaches a multiple of the frame interval (0 included).
  const auto capture = [&] {
    if (frames && !frames->capture_due(episode->sim(), episode->controller())) {
      std::cerr << (final_dir / "frames").string() << ": error: cannot write the frames\n";
      return false;
    }
    return true;
  };
  // Progress in simulated minutes, on a terminal only: piped output stays the run's story.
  experiments::ProgressBar progress(static_cast<std::size_t>(episode->end_ms() / 60'000),
                                    {"cohabit run", "simulated min", true});
  episode->start();
  if (!capture()) return kExitOutputError;
  while (!episode->finished()) {
    episode->step();
    progress.advance_to(static_cast<std::size_t>(episode->sim().now() / 60'000));
    if (!capture()) return kExitOutputError;
  }
  progress.finish();
  const executor::EpisodeResult result = episode->result();
  sim::HomeSim& sim = episode->sim();

  const std::string& true_agenda = episode->def().true_agenda;
  const std::string agenda = true_agenda.empty() ? "human" : "human (" + true_agenda + ")";
  const render::Timeline timeline =
      run_timeline(sim.log(), run.name + ": " + executor::verdict(result) + ", after " +
                                  std::to_string(sim.now() / 60'000) + " simulated minutes",
                   agenda, sim.now());
  const executor::RecognitionRun* recognition = episode->recognition();
  if (!experiments::write_file_atomically((dir / "events.jsonl").string(), sim.log().to_jsonl()) ||
      !experiments::write_file_atomically((dir / "summary.json").string(), executor::summary_json(result)) ||
      (recognition && !experiments::write_file_atomically((dir / "recognition.csv").string(), recognition->csv())) ||
      !experiments::write_file_atomically((dir / "timeline.png").string(), render::encode_png(renderer->draw_timeline(timeline))) ||
      (frames && !frames->finish(timeline))) {
    std::cerr << args.out << ": error: cannot write the run's files\n";
    return kExitOutputError;
  }
  const std::vector<std::string> policies = write_run_policies(*episode, dir, final_dir);
  const bool replaced = staged->replaces();
  std::string commit_error;
  if (!staged->commit(commit_error)) {
    std::cerr << commit_error << '\n';
    return kExitOutputError;
  }
  if (replaced) std::cerr << "cohabit run: replaced the previous run in " << args.out << '\n';
  char planned_text[32];
  std::snprintf(planned_text, sizeof planned_text, "%.3f", result.planned_value);
  const std::string planned = result.planning_status ? planned_text : "nothing";
  std::cout << run.name << " (" << executor::to_string(result.controller) << "): " << executor::verdict(result);
  char line[512];  // the verdict goes out on its own: a retreat's reason may be long
  std::snprintf(line, sizeof line,
                ", after %.1f simulated minutes\nsuccess degree %.3f (planned %s), robot cost %.1f\n"
                "shared-room minutes %.2f, constraint violations %lld s, contacts %zu, battery %.2f\n"
                "planning %.3f s (%s); wrote %s/events.jsonl and %s/summary.json\n",
                result.simulated_minutes,
                result.success_degree, planned.c_str(), result.robot_cost, result.shared_room_minutes,
                static_cast<long long>(result.constraint_violation_seconds), result.contacts, result.battery,
                result.planning_seconds, result.planning_status ? planner::to_string(*result.planning_status) : "no planner",
                args.out.c_str(), args.out.c_str());
  std::cout << line;
  for (const std::string& why : result.planning_why) std::cout << "why: " << why << '\n';
  if (frames && !frames->frames().empty()) {
    const auto& list = frames->frames();
    char timing[96];
    std::snprintf(timing, sizeof timing, "%.1f ms drawing + %.1f ms encoding a frame",
                  frames->timings_ms().first / static_cast<double>(list.size()),
                  frames->timings_ms().second / static_cast<double>(list.size()));
    std::cout << "frames: " << (final_dir / "frames" / list.front().name).string() << " .. "
              << list.back().name << " (" << list.size() << ", one per " << args.frames.every_ms / 1000 << " s; "
              << timing << ")\n"
              << "index: " << (final_dir / "frames" / "index.html").string() << '\n';
  }
  for (const std::string& step : executor::story(result, sim.log())) std::cout << "  " << step << '\n';
  for (const executor::FaultOutcome& fault : result.faults) std::cout << "fault: " << executor::fault_line(fault) << '\n';
  for (const std::string& line : policies) std::cout << line << '\n';
  std::cout << "timeline: " << (final_dir / "timeline.png").string() << '\n';
  if (recognition) std::cout << executor::recognition_line(result) << '\n'
                             << "recognition: " << (final_dir / "recognition.csv").string() << '\n';
  if (frames && !args.frames.video.empty()) {
    // Made from the frames in place, after the run's folder is complete: the video is an extra
    // that may fail (a missing or failing ffmpeg is not bad input: the run and its frames are fine).
    const VideoResult video = encode_video((final_dir / "frames").string(), args.frames.fps, args.frames.video);
    if (video.made)
      std::cout << "video: " << args.frames.video << '\n';
    else
      std::cerr << "cohabit run: warning: " << video.message << '\n';
  }
  if (!result.planning_budget.empty()) {
    std::cerr << "cohabit run: " << result.planning_budget << " ran out while planning ("
              << raise_option(result.planning_stop) << " to raise it): the run followed the best policy found so far\n";
    return kExitBudgetExhausted;
  }
  return kExitDone;
}

}  // namespace

void register_run(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("run", "Plan a scenario and live it out in the simulated home");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("SCENARIO", args->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--out", args->out, "folder for events.jsonl, summary.json, timeline.png and frames/")->required();
  cmd->add_option("--seed", args->seed, "override the scenario's seed")->check(whole_check(ranges::seed()));
  cmd->add_option("--until", args->until,
                  "stop after this much simulated time: minutes (90) or with units (90m, 5h, 1h30m); at most a week")
      ->transform(minutes_transform(ranges::until_minutes()));
  cmd->add_option("--noise", args->noise, "sensor noise knob: 0 perfect, 1 the scenario's model (default: the scenario's)")
      ->check(number_check(ranges::noise()));
  cmd->add_option("--agenda", args->agenda, "the agenda the human really follows (default: the scenario's)");
  cmd->add_option("--sigma", args->sigma,
                  "activity durations drawn from N(d, (SIGMA d)^2) instead of the scenario's model (0: exact)")
      ->check(number_check(ranges::sigma()));
  cmd->add_option("--recognizer", args->recognizer,
                  "where activity ends come from: hmm (the layered recognizer on the sensors) or oracle (the "
                  "simulated human itself); default: the scenario's")
      ->check(CLI::IsMember({"hmm", "oracle"}));
  std::vector<std::string> controllers;
  for (const executor::ControllerKind k : executor::all_controllers()) controllers.emplace_back(executor::to_string(k));
  cmd->add_option("--controller", args->controller,
                  "the robot's brain: human-aware (default), no-monitor, conformant, human-unaware, reactive, oracle "
                  "(docs/executor.md)")
      ->check(CLI::IsMember(controllers));
  cmd->add_option("--max-nodes", args->max_nodes, "planning budget: belief situations expanded (exit 3 when it runs out)")
      ->check(whole_check(ranges::max_nodes()));
  cmd->add_option("--max-seconds", args->max_seconds, "planning budget: wall-clock seconds (exit 3 when it runs out)")
      ->check(number_check(ranges::max_seconds()));
  cmd->add_option("--max-memory", args->max_memory_mb,
                  "planning budget: memory of grounding and search in MiB (exit 3 when it runs out; default: half "
                  "the memory available)")
      ->check(number_check(ranges::max_memory_mib()));
  cmd->add_flag("--no-monitor", args->no_monitor, "with hmm: never replan (the first policy to the end; --controller no-monitor)");
  // Frame options are checked by the parser, so bad ones exit 2 before anything runs.
  cmd->add_option_function<std::string>(
         "--frames-every",
         [args](const std::string& text) {
           if (const auto every = parse_duration(text)) args->frames.every_ms = *every;
         },
         "a frame every DURATION of simulated time (30s, 1m, 5m, 1h; default 1m)")
      ->check(CLI::Validator(
          [](std::string& text) {
            std::string why;
            return parse_duration(text, &why) ? std::string() : why;
          },
          "DURATION"));
  cmd->add_flag_callback("--no-frames", [args] { args->frames.enabled = false; },
                         "write no frames (the timeline is still written)");
  cmd->add_option_function<std::string>(
         "--size",
         [args](const std::string& text) {
           if (const auto size = parse_size(text)) std::tie(args->frames.width, args->frames.height) = *size;
         },
         "frame size in pixels (default 960x640)")
      ->check(CLI::Validator(
          [](std::string& text) {
            std::string why;
            return parse_size(text, &why) ? std::string() : why;
          },
          "WxH"));
  cmd->add_option("--video", args->frames.video, "also encode the frames into this MP4 file (needs ffmpeg)");
  cmd->add_option("--fps", args->frames.fps, "frames per second of the video (default 10)")
      ->check(whole_check(ranges::count(120, "frames per second")));
  cmd->footer("Writes DIR/events.jsonl, DIR/summary.json, DIR/timeline.png, DIR/recognition.csv (with sensors)\nand, unless --no-frames,"
              " "
              "DIR/frames/NNNNNN.png and DIR/frames/index.html. Without ffmpeg, --video only warns.\n"
              "Exit status: 0 done (also when ffmpeg is missing), 1 no off-screen GL, 2 bad input, 3 the planning budget ran out,\n"
              "4 the files could not be written.");
  cmd->callback([args, &exit_code] {
    if (!args->frames.enabled && !args->frames.video.empty()) {
      std::cerr << "cohabit run: error: --video needs frames; drop --no-frames\n";
      exit_code = kExitBadInput;
      return;
    }
    exit_code = run_scenario(*args);
  });
}

}  // namespace cohabit::app
