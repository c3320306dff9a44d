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
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "experiments/file_io.h"
#include "app/frames.h"
#include "app/loader/home_loader.h"
#include "app/loader/scenario_loader.h"
#include "app/loader/yaml_loader.h"
#include "app/run_timeline.h"
#include "executor/monitor.h"
#include "executor/policy_controller.h"
#include "executor/recognition_run.h"
#include "executor/scenario_setup.h"
#include "executor/state_mapping.h"
#include "sim/motion.h"
#include "planner/policy.h"
#include "planner/search.h"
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
  FrameOptions frames;
};

int bad(planner::Diagnostics& diags) {
  diags.sort();
  std::cerr << diags.format();
  return kExitBadInput;
}


/// summary.json's "recognizer" block: which one, and how it did (null figures when unknown).
nlohmann::json recognition_summary(const executor::RecognizerConfig& config, const executor::RecognitionRun* run,
                                   const executor::Monitor* monitor) {
  nlohmann::json j = {{"kind", std::string(executor::to_string(config.kind))}};
  if (run == nullptr) return j;
  const executor::RecognitionScore s = run->score();
  const auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  j["activity_accuracy"] = s.activity_accuracy();
  j["hmm_activity_accuracy"] = s.hmm_activity_accuracy();
  j["scored_minutes"] = s.slices;
  j["divergence_minute"] = opt(s.divergence_minute);
  j["true_agenda_most_probable_from_minute"] = opt(s.identified_minute);
  j["agenda_delay_minutes"] = opt(s.delay_minutes());
  j["completions_detected"] = s.completions;
  j["training_days"] = s.training.days;
  j["training_minutes"] = s.training.slices;
  nlohmann::json replans = nlohmann::json::array();
  if (monitor != nullptr)
    for (const executor::ReplanRecord& r : monitor->history()) {
      nlohmann::json agendas = nlohmann::json::object();
      for (const recognition::AgendaProbability& a : r.agendas) agendas[a.name] = a.probability;
      replans.push_back({{"minute", r.minute},
                         {"reason", std::string(executor::to_string(r.reason))},
                         {"agendas", agendas},
                         {"value", r.value},
                         {"cost", r.cost},
                         {"adopted", r.adopted},
                         {"expected_place", r.expected_place},
                         {"seconds", r.seconds}});
    }
  j["monitor"] = monitor != nullptr;
  j["replans"] = replans;
  return j;
}

/// The line `cohabit run` prints about the recognizer.
std::string recognition_line(const executor::ScenarioDef& def, const executor::RecognitionRun& run,
                             const executor::Monitor* monitor) {
  const executor::RecognitionScore s = run.score();
  char line[320];
  std::snprintf(line, sizeof line, "recognizer %s (noise %.2f): activity accuracy %.3f (HMM alone %.3f)",
                std::string(executor::to_string(def.recognizer.kind)).c_str(), def.noise, s.activity_accuracy(),
                s.hmm_activity_accuracy());
  std::string out = line;
  if (s.identified_minute) {
    std::snprintf(line, sizeof line, ", %s most probable from minute %.0f", def.true_agenda.c_str(), *s.identified_minute);
    out += line;
    if (const auto d = s.delay_minutes()) {
      std::snprintf(line, sizeof line, " (%+.0f min after the agendas part)", *d);
      out += line;
    }
  } else {
    out += ", " + def.true_agenda + " never the most probable at the end";
  }
  if (monitor != nullptr) out += ", " + std::to_string(monitor->history().size()) + " replans";
  return out;
}

int run_scenario(const RunArgs& args) {
  planner::Diagnostics diags;
  auto scenario = load_scenario_file(args.scenario, diags);
  if (!scenario) return bad(diags);
  auto plan = load_home_file(scenario->home, diags);
  std::unique_ptr<planner::Problem> problem = load_grounded_problem(scenario->problem, diags);
  if (!plan || !problem) return bad(diags);
  if (args.seed) scenario->def.seed = *args.seed;
  if (args.noise) scenario->def.noise = *args.noise;
  if (!args.agenda.empty()) scenario->def.true_agenda = args.agenda;
  if (args.sigma) {
    scenario->def.durations.kind = *args.sigma > 0 ? sim::DurationModel::Kind::normal : sim::DurationModel::Kind::exact;
    scenario->def.durations.relative_sigma = *args.sigma;
  }
  executor::RecognizerConfig& recognizer = scenario->def.recognizer;
  if (args.recognizer == "hmm") recognizer.kind = executor::RecognizerConfig::Kind::hmm;
  if (args.recognizer == "oracle") recognizer.kind = executor::RecognizerConfig::Kind::oracle;
  if (args.no_monitor) recognizer.monitor = false;
  const bool use_hmm = recognizer.kind == executor::RecognizerConfig::Kind::hmm;
  if (use_hmm && scenario->def.sensors.empty())
    diags.error(scenario->loc, "--recognizer hmm needs sensors, and the scenario has none (add a 'sensors' section)");
  check_scenario_sensors(*scenario, *plan, diags);
  // Every activity's place and appliance must be in the home: report them where they are written.
  for (const auto& [action, place] : scenario->def.places) {
    const planner::SourceLoc& at = scenario->place_locs.count(action) ? scenario->place_locs.at(action) : scenario->loc;
    if (!sim::resolve_place(*plan, place.place))
      diags.error(at, "the home has no room or item '" + place.place + "' (the place of '" + action + "')");
    if (!place.appliance.empty() && !sim::resolve_place(*plan, place.appliance))
      diags.error(at, "the home has no item '" + place.appliance + "' (the appliance of '" + action + "')");
  }
  if (!args.agenda.empty() &&
      std::none_of(problem->agendas.begin(), problem->agendas.end(),
                   [&](const planner::Agenda& a) { return a.name == args.agenda; })) {
    std::string names;
    for (const planner::Agenda& a : problem->agendas) names += (names.empty() ? "" : ", ") + a.name;
    std::cerr << "cohabit run: error: --agenda " << args.agenda << ": the problem " << scenario->problem
              << " has no such agenda (it has " << names << ")\n";
    return kExitBadInput;
  }
  if (!diags.ok()) return bad(diags);

  sim::HomeSimDef def;
  try {
    def = executor::make_home_sim_def(*problem, *plan, scenario->def);
  } catch (const executor::ScenarioError& e) {
    diags.error(scenario->agenda_loc.line > 0 ? scenario->agenda_loc : scenario->loc, e.what());
    return bad(diags);
  }

  planner::Search search(*problem, {});
  const auto t0 = std::chrono::steady_clock::now();
  const planner::SearchStatus status = search.solve();
  const double planning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const planner::Policy policy = planner::extract_policy(search);

  sim::HomeSim sim(*plan, std::move(def));
  std::unique_ptr<executor::PolicyController> controller;
  std::unique_ptr<executor::RecognitionRun> recognition;
  std::unique_ptr<executor::Monitor> monitor;
  try {
    executor::ControllerOptions options;
    options.recognized_activity_ends = use_hmm;
    controller = std::make_unique<executor::PolicyController>(search, policy, sim, options);
    // The recognizer runs whenever there are sensors: it steers the policy with hmm, and is only
    // scored alongside with the oracle.
    if (!scenario->def.sensors.empty())
      recognition = std::make_unique<executor::RecognitionRun>(*problem, *plan, scenario->def, sim, controller.get());
    if (use_hmm && recognizer.monitor) {
      monitor = std::make_unique<executor::Monitor>(*problem, *controller, *recognition);
      controller->set_replanner([m = monitor.get()](executor::ReplanReason why) { return (*m)(why); });
    }
  } catch (const std::exception& e) {
    diags.error(scenario->loc, e.what());
    return bad(diags);
  }
  const double until = args.until.value_or(scenario->until_minutes.value_or(problem->horizon + 30.0));
  const bool until_given = args.until || scenario->until_minutes;
  auto limit = static_cast<sim::SimTime>(until * 60'000.0);

  // The renderer is made before the run, so that a machine without OSMesa fails before anything
  // is written; it draws the timeline even with --no-frames.
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = std::make_unique<render::Renderer>();
  } catch (const render::RenderError& e) {
    std::cerr << "cohabit run: error: cannot draw pictures: " << e.what() << '\n';
    return kExitInternalError;
  }
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  const std::filesystem::path dir(args.out);
  const SceneSource source{scenario->name, recognition.get()};
  std::optional<FrameRecorder> frames;
  if (args.frames.enabled) frames.emplace(args.frames, args.out, *renderer, source);
  const auto capture = [&] {
    if (frames && !frames->capture_due(sim, *controller)) {
      std::cerr << frames->frames_dir() << ": error: cannot write the frames\n";
      return false;
    }
    return true;
  };

  // Run second by second, measuring the interaction constraints on the ground truth; a frame
  // is taken whenever the clock reaches a multiple of the frame interval (0 included).
  controller->start();
  if (!capture()) return kExitBadInput;
  // Each constraint is progressed on its own, so every violation can be named; one that fails is
  // counted for that second and starts afresh.
  std::vector<planner::FormulaId> ic;
  for (const planner::NamedFormula& c : problem->constraints) ic.push_back(c.formula);
  std::int64_t violation_s = 0;
  nlohmann::json violations = nlohmann::json::array();
  constexpr std::size_t kMaxListed = 1000;
  const std::vector<planner::Value> defaults = problem->initial_states.front().values;
  while (!controller->finished() && sim.now() < limit) {
    // Without an explicit end, a replan that moved the horizon (a human running late) moves the
    // end of the run with it.
    if (!until_given)
      limit = std::max(limit, (controller->search().space().problem().horizon + 30) * executor::kMsPerMinute);
    const sim::SimTime before = sim.now();
    sim.run_until(std::min(limit, sim.now() + 1000));
    if (recognition) recognition->after_step(sim.now() - before);
    if (!capture()) return kExitBadInput;
    const auto state = executor::planner_state(*problem, sim, {}, defaults);
    bool violated = false;
    for (std::size_t i = 0; i < ic.size(); ++i) {
      ic[i] = problem->pool.progress(ic[i], state, static_cast<planner::Time>(sim.now() / 60'000), *problem);
      if (ic[i] != planner::FormulaPool::kFalse) continue;
      violated = true;
      if (violations.size() < kMaxListed)
        violations.push_back({{"time_s", static_cast<double>(sim.now()) / 1000.0},
                              {"constraint", problem->constraints[i].name},
                              {"robot_room", sim::room_name_at(*plan, sim.world().position(sim::Agent::robot))},
                              {"human_room", sim::room_name_at(*plan, sim.world().position(sim::Agent::human))}});
      ic[i] = problem->constraints[i].formula;
    }
    if (violated) ++violation_s;
  }

  const auto final_state = executor::planner_state(*problem, sim, {}, defaults);
  nlohmann::json goals = nlohmann::json::array();
  double degree = 0;
  for (const planner::Goal& g : problem->goals) {
    const bool achieved = problem->pool.holds(g.formula, final_state, static_cast<planner::Time>(sim.now() / 60'000), *problem);
    if (achieved) degree += g.weight;
    goals.push_back({{"name", g.name}, {"weight", g.weight}, {"achieved", achieved}});
  }
  double cost = 0;
  for (const executor::Visit& visit : controller->visits()) {
    const planner::PolicyNode& node = visit.policy->nodes[static_cast<std::size_t>(visit.node)];
    if (node.terminal()) continue;
    // The action's cost in the state the planner expected there (the most likely situation).
    const planner::Space& space = visit.search->space();
    const planner::Problem& p = space.problem();
    const auto belief = space.belief(node.belief);
    const auto best = std::max_element(belief.begin(), belief.end(), [](const auto& a, const auto& b) {
      return a.probability < b.probability;
    });
    const planner::Situation& sit = space.situation(best->situation);
    cost += std::max(0, p.pool.eval(p.robot_actions[static_cast<std::size_t>(node.action)].cost,
                                    space.state(sit.state), sit.rt, p));
  }
  nlohmann::json summary = {
      {"scenario", scenario->name},
      {"outcome", std::string(executor::to_string(controller->outcome()))},
      {"simulated_minutes", static_cast<double>(sim.now()) / 60'000.0},
      {"goals", goals},
      {"success_degree", degree},
      {"planned_value", policy.root().value},
      {"planned_cost", policy.root().cost},
      {"robot_cost", cost},
      {"shared_room_minutes", sim.shared_room_minutes()},
      {"constraint_violation_seconds", violation_s},
      {"constraint_violations", violations},
      {"contacts", sim.contacts()},
      {"battery", sim.battery()},
      {"robot_distance_m", sim.distance_travelled(sim::Agent::robot)},
      {"human_distance_m", sim.distance_travelled(sim::Agent::human)},
      {"planning_seconds", planning_s},
      {"planning_status", planner::to_string(status)},
      {"policy_nodes_visited", controller->nodes_visited().size()},
      {"seed", scenario->def.seed},
      {"noise", scenario->def.noise}};
  summary["recognizer"] = recognition_summary(scenario->def.recognizer, recognition.get(), monitor.get());

  const std::string agenda = scenario->def.true_agenda.empty() ? "human" : "human (" + scenario->def.true_agenda + ")";
  const render::Timeline timeline =
      run_timeline(sim.log(), scenario->name + ": " + std::string(executor::to_string(controller->outcome())) +
                                          " after " + std::to_string(sim.now() / 60'000) + " simulated minutes",
                   agenda, sim.now());
  if (ec || !experiments::write_file_atomically((dir / "events.jsonl").string(), sim.log().to_jsonl()) ||
      !experiments::write_file_atomically((dir / "summary.json").string(), summary.dump(2) + "\n") ||
      (recognition && !experiments::write_file_atomically((dir / "recognition.csv").string(), recognition->csv())) ||
      !experiments::write_file_atomically((dir / "timeline.png").string(),
                                          render::encode_png(renderer->draw_timeline(timeline))) ||
      (frames && !frames->finish())) {
    std::cerr << args.out << ": error: cannot write the run's files\n";
    return kExitBadInput;
  }
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: %s after %.1f simulated minutes\nsuccess degree %.3f (planned %.3f), robot cost %.1f\n"
                "shared-room minutes %.2f, constraint violations %lld s, contacts %zu, battery %.2f\n"
                "planning %.3f s (%s); wrote %s/events.jsonl and %s/summary.json\n",
                scenario->name.c_str(), std::string(executor::to_string(controller->outcome())).c_str(),
                static_cast<double>(sim.now()) / 60'000.0, degree, policy.root().value, cost,
                sim.shared_room_minutes(), static_cast<long long>(violation_s), sim.contacts(), sim.battery(),
                planning_s, planner::to_string(status), args.out.c_str(), args.out.c_str());
  std::cout << line;
  if (frames && !frames->frames().empty()) {
    const auto& list = frames->frames();
    char timing[96];
    std::snprintf(timing, sizeof timing, "%.1f ms drawing + %.1f ms encoding a frame",
                  frames->timings_ms().first / static_cast<double>(list.size()),
                  frames->timings_ms().second / static_cast<double>(list.size()));
    std::cout << "frames: " << (std::filesystem::path(frames->frames_dir()) / list.front().name).string() << " .. "
              << list.back().name << " (" << list.size() << ", one per " << args.frames.every_ms / 1000 << " s; "
              << timing << ")\n"
              << "index: " << (std::filesystem::path(frames->frames_dir()) / "index.html").string() << '\n';
  }
  std::cout << "timeline: " << (dir / "timeline.png").string() << '\n';
  if (recognition) std::cout << recognition_line(scenario->def, *recognition, monitor.get()) << '\n'
                             << "recognition: " << (dir / "recognition.csv").string() << '\n';
  if (frames && !args.frames.video.empty()) {
    // A missing or failing ffmpeg is not bad input: the run and its frames are fine.
    if (frames->video().made)
      std::cout << "video: " << args.frames.video << '\n';
    else
      std::cerr << "cohabit run: warning: " << frames->video().message << '\n';
  }
  return kExitDone;
}

}  // namespace

void register_run(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("run", "Plan a scenario and live it out in the simulated home");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("SCENARIO", args->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--out", args->out, "folder for events.jsonl, summary.json, timeline.png and frames/")->required();
  cmd->add_option("--seed", args->seed, "override the scenario's seed");
  cmd->add_option("--until", args->until, "stop after this many simulated minutes")->check(CLI::PositiveNumber);
  cmd->add_option("--noise", args->noise, "sensor noise knob: 0 perfect, 1 the scenario's model (default: the scenario's)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--agenda", args->agenda, "the agenda the human really follows (default: the scenario's)");
  cmd->add_option("--sigma", args->sigma,
                  "activity durations drawn from N(d, (SIGMA d)^2) instead of the scenario's model (0: exact)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--recognizer", args->recognizer,
                  "where activity ends come from: hmm (the layered recognizer on the sensors) or oracle (the "
                  "simulated human itself); default: the scenario's")
      ->check(CLI::IsMember({"hmm", "oracle"}));
  cmd->add_flag("--no-monitor", args->no_monitor, "with hmm: never replan (the first policy to the end)");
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
  cmd->add_option("--fps", args->frames.fps, "frames per second of the video (default 10)")->check(CLI::Range(1, 120));
  cmd->footer("Writes DIR/events.jsonl, DIR/summary.json, DIR/timeline.png, DIR/recognition.csv (with sensors)\nand, unless --no-frames,"
              " "
              "DIR/frames/NNNNNN.png and DIR/frames/index.html. Without ffmpeg, --video only warns.\n"
              "Exit status: 0 done (also when ffmpeg is missing), 1 no off-screen GL, 2 bad input.");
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
