// The executor dispatching several robots (docs/planner.md D6; docs/executor.md, "Several
// robots"): scenarios/three-rooms/two-robots-run.yaml lived out by the JointController, a robot
// body per declared robot, each docking in its own bay, the joint policy followed node by node at
// the earliest end of any robot's action, with the robots that ended and what they saw.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "executor/episode.h"
#include "executor/joint_controller.h"
#include "executor/scenario_setup.h"
#include "executor/state_mapping.h"
#include "sim/motion.h"
#include "tests/executor/scenario_file.h"

namespace cohabit::executor {
namespace {

Scenario load(const std::string& path) { return load_scenario_file(path); }

const Scenario& two_robots() {
  static const Scenario s = load("scenarios/three-rooms/two-robots-run.yaml");
  return s;
}

EpisodeOptions options(const std::string& agenda, ControllerKind kind = ControllerKind::human_aware) {
  EpisodeOptions o;
  o.controller = kind;
  o.true_agenda = agenda;
  return o;
}

struct Lived {
  EpisodeResult result;
  std::vector<sim::Event> events;
  std::uint64_t hash = 0;
  std::vector<sim::Vec2> robots;  // where each robot ended
};

Lived run(const EpisodeOptions& o, const Scenario& scenario = two_robots()) {
  Episode e(scenario, o);
  e.start();
  while (!e.finished()) e.step();
  Lived r;
  r.result = e.result();
  r.events = e.sim().log().events();
  r.hash = e.sim().log().hash();
  for (std::size_t k = 0; k < e.sim().robot_count(); ++k)
    r.robots.push_back(e.sim().world().position(sim::Agent::robot_number(k)));
  return r;
}

TEST(JointController, BothRobotsCleanAtOnceAndDockInTheirBays) {
  ASSERT_TRUE(two_robots().problem.several_robots());
  const Lived r = run(options("A2"));
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_EQ(r.result.success_degree, 1.0);
  EXPECT_EQ(r.result.constraint_violation_seconds, 0);
  EXPECT_EQ(r.result.contacts, 0u);
  EXPECT_DOUBLE_EQ(r.result.robot_cost, 11.0) << "the plan's cost, summed over the robots";
  // Both cleans start at the same millisecond, each by its own robot.
  std::map<std::string, std::int64_t> clean_start;
  std::set<std::string> who;
  for (const sim::Event& e : r.events) {
    if (e.kind == "robot-command-start") who.insert(e.who);
    if (e.kind == "robot-command-start" && e.detail("command") == "clean") clean_start[e.who] = e.time;
  }
  EXPECT_EQ(who, (std::set<std::string>{"v1", "v2"}));
  ASSERT_EQ(clean_start.size(), 2u);
  EXPECT_EQ(clean_start["v1"], clean_start["v2"]);
  // Each robot ended docked, in its own bay.
  const sim::FloorPlan& plan = two_robots().plan;
  ASSERT_EQ(r.robots.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_LT(sim::distance(r.robots[k], *sim::dock_bay(plan, k)), 0.05) << k;
  EXPECT_GT(sim::distance(r.robots[0], r.robots[1]), 0.34) << "two bodies, apart";
}

TEST(JointController, NodesComeAtTheEarliestEndAndEdgesNameWhoEnded) {
  const Lived r = run(options("A2"));
  std::size_t nodes = 0, single = 0;
  for (const sim::Event& e : r.events) {
    if (e.who != "controller") continue;
    EXPECT_NE(e.kind, "controller-late");
    EXPECT_NE(e.kind, "unexpected-observation");
    if (e.kind == "policy-node") {
      // Oracle activity ends, no late command: every node at the minute of its belief.
      EXPECT_EQ(e.time, std::stoll(e.detail("rt")) * 60'000) << e.detail("node");
      ++nodes;
    }
    if (e.kind == "policy-edge") {
      EXPECT_FALSE(e.detail("ended").empty());
      if (e.detail("ended") == "v1") ++single;  // after v2 stopped, or while it drives
    }
  }
  EXPECT_GE(nodes, 10u);
  EXPECT_GE(single, 1u) << "some decision is v1's alone";
}

TEST(JointController, TheBranchFollowsWhatWasSeen) {
  const Lived a1 = run(options("A1"));
  const Lived a2 = run(options("A2"));
  EXPECT_EQ(a1.result.success_degree, 1.0);
  auto branch = [](const Lived& r) {
    std::string out;
    for (const sim::Event& e : r.events)
      if (e.kind == "policy-edge" && e.detail("branch") == "true") out = e.detail("observations");
    return out;
  };
  EXPECT_EQ(branch(a1), "[human-in = r2][]") << "her return to r2 seen, v1 ending alone";
  EXPECT_EQ(branch(a2), "[]");
}

TEST(JointController, TheSameSeedGivesTheSameRun) {
  EXPECT_EQ(run(options("A1")).hash, run(options("A1")).hash);
}

TEST(JointController, ALateNodeIsCaughtUpInTheWaitsThatFollow) {
  // The HMM reports her moves to r2 and r3 two minutes late: node 6 begins 2 minutes behind the
  // plan, and the robots' later waits and move paddings shrink until they are on its minutes
  // again, so that v1 is docked before she comes back to r2 (A1). Before, the robots stayed 2
  // minutes behind to the end, and v1 crossed r2 as she came in: 56 s of violation, a contact.
  for (const char* agenda : {"A1", "A2"}) {
    EpisodeOptions o = options(agenda);
    o.recognizer = RecognizerConfig::Kind::hmm;
    const Lived r = run(o);
    EXPECT_EQ(r.result.outcome, RunOutcome::success) << agenda;
    EXPECT_EQ(r.result.constraint_violation_seconds, 0) << agenda;
    EXPECT_EQ(r.result.contacts, 0u) << agenda;
    std::int64_t most_behind = 0;
    std::int64_t last_node_behind = -1;
    for (const sim::Event& e : r.events) {
      if (e.kind != "policy-node") continue;
      const std::string behind = e.detail("behind-ms");
      last_node_behind = behind.empty() ? 0 : std::stoll(behind);
      most_behind = std::max(most_behind, last_node_behind);
      // Never ahead of the plan, and behind only by what the event says.
      EXPECT_EQ(e.time, std::stoll(e.detail("rt")) * 60'000 + last_node_behind) << agenda << " " << e.detail("node");
    }
    EXPECT_GE(most_behind, 60'000) << agenda << ": some node began late";
    EXPECT_EQ(last_node_behind, 0) << agenda << ": the end is on the plan's minute";
  }
}

TEST(JointController, ABranchWaitsWhileAnEdgeExpectsMoreOfHer) {
  // At node 11 (rt 30-32) the policy branches on whether her return to r2 is seen by minute 32;
  // the HMM reports it minutes after it. Without waiting the robots took the "not seen" edge and
  // met her report at the next node, where no edge expects it.
  EpisodeOptions o = options("A1");
  o.recognizer = RecognizerConfig::Kind::hmm;
  const Lived r = run(o);
  bool waited = false;
  std::string branch;
  for (const sim::Event& e : r.events) {
    if (e.kind == "controller-wait-for-recognition" && e.detail("reason") == "an edge expects more of the human")
      waited = true;
    if (e.kind == "policy-edge" && e.detail("branch") == "true") branch = e.detail("observations");
    EXPECT_NE(e.kind, "unexpected-observation");
  }
  EXPECT_TRUE(waited);
  EXPECT_EQ(branch, "[human-in = r2][]") << "the edge of her return, once reported";
}

TEST(JointController, GuardedMovesHoldWhileSheIsWhereTheyGo) {
  // v1's first move (node 5) goes to r2: with the human believed in r2 it holds, looking again
  // every 10 s, and drives once she is believed elsewhere; the unguarded controller drives.
  const Scenario& s = two_robots();
  planner::Search search(s.problem, planner::SearchOptions{});
  search.solve();
  const planner::Policy policy = planner::extract_policy(search);
  auto live = [&](bool guard, sim::SimTime leaves_ms) {
    sim::HomeSim home(s.plan, make_home_sim_def(s.problem, s.plan, s.def));
    ControllerOptions o;
    o.guard = guard;
    JointController c(search, policy, home, o);
    c.set_human_place([&home, leaves_ms] { return home.now() < leaves_ms ? std::string("r2") : std::string("r3"); });
    c.run(60 * 60'000);
    std::vector<sim::Event> holds;
    sim::SimTime v1_drives = -1;
    for (const sim::Event& e : home.log().events()) {
      if (e.kind == "controller-hold") holds.push_back(e);
      if (v1_drives < 0 && e.kind == "robot-command-start" && e.who == "v1" && e.detail("command") == "go-to" &&
          e.detail("arg") == "r2")
        v1_drives = e.time;
    }
    return std::pair(holds, v1_drives);
  };
  const auto [free_holds, free_drive] = live(false, 15 * 60'000);
  EXPECT_TRUE(free_holds.empty());
  EXPECT_GT(free_drive, 0);
  EXPECT_LT(free_drive, 12 * 60'000) << "on the plan's time";
  const auto [holds, drive] = live(true, 15 * 60'000);
  ASSERT_EQ(holds.size(), 1u) << "one event per held move";
  EXPECT_EQ(holds[0].detail("robot"), "v1");
  EXPECT_EQ(holds[0].detail("action"), "robot-move(v1,r2)");
  EXPECT_EQ(holds[0].detail("human_room"), "r2");
  EXPECT_GE(drive, 15 * 60'000) << "held until she was believed gone";
  EXPECT_LT(drive, 15 * 60'000 + 10'001);
}

TEST(JointController, GuardedRobotsGoOnAlongTheLikeliestEdgeWhenNothingMatches) {
  // With noisy sensors the HMM misses her move to r2 (seed from a sweep row): no edge of node 5
  // matches. Unguarded (no-monitor) the run ends there with v1 in r2, where she comes back to
  // watch tv: 1 117 s of violation. Guarded without a monitor (the oracle, which never replans)
  // the robots go on along the most probable edge, logged `forced`, and finish without breaking
  // a constraint. (human-aware asks its monitor instead: the next test.)
  EpisodeOptions o = options("A1", ControllerKind::no_monitor);
  o.recognizer = RecognizerConfig::Kind::hmm;
  o.noise = 1;
  o.sigma = 0.2;
  o.seed = 7395350406526607891ULL;
  const Lived stopped = run(o);
  EXPECT_EQ(stopped.result.outcome, RunOutcome::unexpected_observation);
  EXPECT_GT(stopped.result.constraint_violation_seconds, 600);
  o.controller = ControllerKind::oracle;
  const Lived went_on = run(o);
  EXPECT_EQ(went_on.result.outcome, RunOutcome::success);
  EXPECT_EQ(went_on.result.success_degree, 1.0);
  EXPECT_EQ(went_on.result.constraint_violation_seconds, 0);
  EXPECT_EQ(went_on.result.replan_count, 0u);
  std::size_t forced = 0;
  for (const sim::Event& e : went_on.events) forced += e.kind == "unexpected-observation" && !e.detail("forced").empty();
  EXPECT_GE(forced, 1u);
}

TEST(JointController, TheMonitorReplansWhenSheIsBelievedElsewhere) {
  // Her tea ends early (sigma 0.2, seed from a sweep row): at minute 8 the recognizer has her in
  // r2, where no situation of node 4 or its successors has her. Without the monitor (no-monitor)
  // the run ends at minute 10 on her moves, which node 4 does not expect. human-aware asks the
  // monitor at that decision (`human-elsewhere`) and follows a new joint plan from minute 8
  // (plan 1). The only seconds of violation come at minute 26.7, when her reading ends early too
  // and she walks into r2 as v1 waits there to dock: it leaves by its own move (`early`) as soon
  // as she is seen (the recognizer's delay and the drive out, under 10 s).
  EpisodeOptions o = options("A1", ControllerKind::no_monitor);
  o.recognizer = RecognizerConfig::Kind::hmm;
  o.sigma = 0.2;
  o.seed = 15871068947417075085ULL;
  const Lived alone = run(o);
  EXPECT_EQ(alone.result.outcome, RunOutcome::unexpected_observation);
  EXPECT_EQ(alone.result.replan_count, 0u);
  o.controller = ControllerKind::human_aware;
  const Lived replanned = run(o);
  EXPECT_EQ(replanned.result.outcome, RunOutcome::success);
  EXPECT_EQ(replanned.result.success_degree, 1.0);
  EXPECT_LE(replanned.result.constraint_violation_seconds, 10);
  ASSERT_FALSE(replanned.result.replans.empty());
  EXPECT_TRUE(replanned.result.replans.front().adopted);
  EXPECT_EQ(replanned.result.replans.front().reason, ReplanReason::human_elsewhere);
  EXPECT_EQ(replanned.result.replans.front().minute, 8.0);
  bool elsewhere = false;
  bool new_plan_entered = false;
  bool left_early = false;
  for (const sim::Event& e : replanned.events) {
    elsewhere |= e.kind == "human-elsewhere" && e.time == 8 * 60'000 && e.detail("human_room") == "r2";
    new_plan_entered |= e.kind == "policy-node" && e.detail("plan") == "1" && e.time == 8 * 60'000;
    left_early |= e.kind == "controller-escape" && e.detail("early") == "true" && e.detail("robot") == "v1";
  }
  EXPECT_TRUE(elsewhere);
  EXPECT_TRUE(new_plan_entered);
  EXPECT_TRUE(left_early);
}

/// tests/data/executor/two-robots-apart-run.yaml: the robots' actions end at different minutes.
const Scenario& two_robots_apart() {
  static const Scenario s = load("tests/data/executor/two-robots-apart-run.yaml");
  return s;
}

/// The controller-escape events of a run, and whether one came back.
struct Escapes {
  std::vector<const sim::Event*> escapes;
  std::size_t back = 0;
};
Escapes escapes_of(const Lived& run) {
  Escapes e;
  for (const sim::Event& ev : run.events) {
    if (ev.kind == "controller-escape") e.escapes.push_back(&ev);
    e.back += ev.kind == "controller-escape-back";
  }
  return e;
}

/// A sweep row of two-robots-apart-run.yaml under human-aware (A1, the HMM recognizer, noise 0,
/// durations spread by `sigma`): it ends `success`, breaking a constraint for 10 s at most.
Lived run_apart(double sigma, std::uint64_t seed) {
  EpisodeOptions o = options("A1");
  o.recognizer = RecognizerConfig::Kind::hmm;
  o.sigma = sigma;
  o.seed = seed;
  Lived r = run(o, two_robots_apart());
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_LE(r.result.constraint_violation_seconds, 10);
  return r;
}

TEST(JointController, ABusyRobotGoesOnWithItsActionAcrossAReplan) {
  // tests/data/executor/two-robots-apart.yaml: v2 drives slowly, so the robots' actions end
  // apart. Her reading ends early (sigma 0.6, seed from a sweep row) and she walks into r2 at
  // minute 22.3, where v2 is cleaning: it cuts the clean short and leaves for the dock, and gives
  // the clean up at minute 23, when it would have ended. The monitor replans there (reason
  // `command-failed`, the world being off the plan) with v1 still busy with its wait until
  // minute 24, under way in its problem (Problem::under_way, D6): the new plan's root gives v2
  // alone an action, and v1's one wait command goes on to its planned end.
  const Lived r = run_apart(0.6, 12987548802241967490ULL);
  const ReplanRecord* busy = nullptr;
  for (const ReplanRecord& rec : r.result.replans)
    if (rec.minute == 23.0) busy = &rec;
  ASSERT_NE(busy, nullptr) << "a replan at minute 23, v1 waiting";
  EXPECT_TRUE(busy->adopted);
  EXPECT_EQ(busy->reason, ReplanReason::command_failed);
  std::size_t v1_starts = 0;
  sim::SimTime v1_end = -1;
  std::string root_action;
  for (const sim::Event& e : r.events) {
    // v1's wait runs from minute 22 to 24 (the replan at 23 falls inside it).
    if (e.time >= 22 * 60'000 && e.time < 24 * 60'000 && e.who == "v1" && e.kind == "robot-command-start") ++v1_starts;
    if (e.time > 22 * 60'000 && e.who == "v1" && e.kind == "robot-command-end" && v1_end < 0) v1_end = e.time;
    if (e.kind == "policy-node" && e.time == 23 * 60'000 && e.detail("node") == "0") root_action = e.detail("action");
  }
  EXPECT_EQ(v1_starts, 1u) << "v1's wait is not started again";
  EXPECT_EQ(v1_end, 24 * 60'000) << "it ends when it was planned to";
  EXPECT_EQ(root_action, "stop(v2)") << "the new plan's root leaves the busy v1 out";
}

TEST(JointController, ARobotCleaningWhereSheComesCutsTheCleanShortAndLeaves) {
  // Her reading ends 14 minutes early (two-robots-apart.yaml, sigma 0.4, seed from a sweep row)
  // and she is back in r2 at minute 18.5, where v2 cleans until minute 21. It cuts the clean
  // short as soon as she is believed there (`controller-escape` with `cut: clean` and the ms
  // left), leaves for the dock, and gives the clean up at minute 21 with her still in r2
  // (`controller-clean-given-up`); the monitor replans from there, r2 still dirty. Before the
  // robots could leave a clean, v2 cleaned on beside her for 152 s.
  const Lived r = run_apart(0.4, 11893373367354957807ULL);
  const Escapes e = escapes_of(r);
  ASSERT_GE(e.escapes.size(), 1u);
  const sim::Event& cut = *e.escapes[0];
  EXPECT_EQ(cut.detail("robot"), "v2");
  EXPECT_EQ(cut.detail("cut"), "clean");
  EXPECT_EQ(cut.detail("from"), "r2");
  EXPECT_EQ(cut.detail("to"), "dock");
  EXPECT_EQ(std::stoll(cut.detail("left_ms")), 150'000);
  const sim::Event* given_up = nullptr;
  for (const sim::Event& ev : r.events)
    if (ev.kind == "controller-clean-given-up") given_up = &ev;
  ASSERT_NE(given_up, nullptr);
  EXPECT_EQ(given_up->time, cut.time + 150'000) << "when the clean would have ended";
  EXPECT_EQ(given_up->detail("at"), "dock");
  ASSERT_FALSE(r.result.replans.empty());
  EXPECT_EQ(r.result.replans.back().minute, 21.0);
  EXPECT_TRUE(r.result.replans.back().adopted);
}

TEST(JointController, ACleanCutShortIsTakenUpAgainWhenSheHasGone) {
  // two-robots-run.yaml (A2): v2 cleans r2 from minute 14 to 24. She is believed in r2 from
  // minute 16 to 18 (a false belief: the guard acts on it all the same): v2 cuts its clean short
  // and leaves for the dock, comes back once she is believed gone (`controller-escape-back`),
  // and cleans again for the time it had left, late; the decision waits for it, the run ends
  // `success` and r2 is clean.
  const Scenario& s = two_robots();
  planner::Search search(s.problem, planner::SearchOptions{});
  search.solve();
  const planner::Policy policy = planner::extract_policy(search);
  sim::HomeSim home(s.plan, make_home_sim_def(s.problem, s.plan, s.def));
  ControllerOptions guarded;
  guarded.guard = true;
  JointController c(search, policy, home, guarded);
  c.set_human_place([&home] {
    const sim::SimTime t = home.now();
    if (t < 10 * 60'000) return std::string("r1");
    return t >= 16 * 60'000 && t < 18 * 60'000 ? std::string("r2") : std::string("r3");
  });
  c.run(90 * 60'000);
  EXPECT_EQ(c.outcome(), RunOutcome::success);
  EXPECT_EQ(home.state().dirt_in("r2"), 0.0);
  const sim::Event* cut = nullptr;
  const sim::Event* back = nullptr;
  std::vector<const sim::Event*> cleans;
  for (const sim::Event& e : home.log().events()) {
    if (e.kind == "controller-escape" && e.detail("cut") == "clean") cut = &e;
    if (e.kind == "controller-escape-back") back = &e;
    if (e.kind == "robot-command-start" && e.who == "v2" && e.detail("command") == "clean") cleans.push_back(&e);
    EXPECT_NE(e.kind, "controller-clean-given-up");
  }
  ASSERT_NE(cut, nullptr);
  ASSERT_NE(back, nullptr);
  EXPECT_EQ(cut->detail("robot"), "v2");
  EXPECT_GE(cut->time, 16 * 60'000);
  EXPECT_LT(cut->time, 16 * 60'000 + 3'000) << "at the next look";
  EXPECT_EQ(back->detail("room"), "r2");
  EXPECT_GE(back->time, 18 * 60'000);
  ASSERT_EQ(cleans.size(), 2u) << "the clean, and the rest of it";
  EXPECT_GE(cleans[1]->time, back->time);
  sim::SimTime second_end = -1;
  for (const sim::Event& e : home.log().events())
    if (e.kind == "robot-command-end" && e.who == "v2" && e.time > cleans[1]->time && second_end < 0) second_end = e.time;
  EXPECT_EQ(second_end - cleans[1]->time, std::stoll(cut->detail("left_ms")));
}

/// A sweep row of two-robots-recognized.yaml: the HMM recognizer, durations spread by sigma 0.2.
EpisodeOptions recognized_row(const std::string& agenda, ControllerKind kind, std::uint64_t seed) {
  EpisodeOptions o = options(agenda, kind);
  o.recognizer = RecognizerConfig::Kind::hmm;
  o.sigma = 0.2;
  o.seed = seed;
  return o;
}

TEST(JointController, ARobotAboutToLeaveHerRoomLeavesEarlyWhenSheComes) {
  // Her morning runs long (sigma 0.2, seed from a sweep row): at minute 29 she walks into r2,
  // where v1 waits to drive to the dock. Unguarded (no-monitor) it waits on beside her for 70 s;
  // guarded, it leaves at once by its own move (`early`), and the run breaks the constraint only
  // for the seconds she takes to be seen there and it takes to drive off.
  EpisodeOptions o = recognized_row("A1", ControllerKind::no_monitor, 3102540703467264057ULL);
  const Lived stayed = run(o);
  EXPECT_EQ(stayed.result.outcome, RunOutcome::success);
  EXPECT_GE(stayed.result.constraint_violation_seconds, 60);
  EXPECT_TRUE(escapes_of(stayed).escapes.empty());
  o.controller = ControllerKind::human_aware;
  const Lived left = run(o);
  EXPECT_EQ(left.result.outcome, RunOutcome::success);
  EXPECT_EQ(left.result.success_degree, 1.0);
  EXPECT_LE(left.result.constraint_violation_seconds, 10);
  const Escapes e = escapes_of(left);
  ASSERT_EQ(e.escapes.size(), 1u);
  EXPECT_EQ(e.escapes[0]->detail("robot"), "v1");
  EXPECT_EQ(e.escapes[0]->detail("early"), "true");
  EXPECT_EQ(e.escapes[0]->detail("from"), e.escapes[0]->detail("human_room"));
}

TEST(JointController, ARobotPausingWhereSheComesLeavesForARoomThePlanDoesNotExpectHerIn) {
  // A1, her tea short (seed from a sweep row): she walks into r2 as v1 drives in. Unguarded, the
  // blocked drive fails and so does the run, after 1133 s of violation. Guarded, v1 holds in
  // r2 (she is where it goes), leaves for the dock (a place of its own in r2 where the
  // constraints hold, and the plan never expects her there) 14 s after she came, pauses there,
  // and drives to r2 after her: 20 s of violation (64 s when it could only leave for r1).
  EpisodeOptions o = recognized_row("A1", ControllerKind::no_monitor, 8855394193564467047ULL);
  const Lived unguarded = run(o);
  EXPECT_EQ(unguarded.result.outcome, RunOutcome::command_failed);
  EXPECT_GT(unguarded.result.constraint_violation_seconds, 600);
  o.controller = ControllerKind::human_aware;
  const Lived guarded = run(o);
  EXPECT_EQ(guarded.result.outcome, RunOutcome::success);
  EXPECT_EQ(guarded.result.success_degree, 1.0);
  EXPECT_LT(guarded.result.constraint_violation_seconds, 30);
  const Escapes e = escapes_of(guarded);
  ASSERT_EQ(e.escapes.size(), 1u);
  EXPECT_TRUE(e.escapes[0]->detail("early").empty());
  EXPECT_EQ(e.escapes[0]->detail("from"), "r2");
  EXPECT_EQ(e.escapes[0]->detail("to"), "dock");
  EXPECT_LE(std::stod(e.escapes[0]->detail("expected")), 0.5);
  EXPECT_EQ(e.back, 0u) << "a pause before a drive goes on where the robot is";
}

TEST(JointController, ARobotThatLeftComesBackToWhereThePlanHasIt) {
  // A1 (seed from a sweep row): v1 has moved to r2 and waits for the decision when she comes
  // in. It leaves for the dock (in r2, but where the constraints hold), and the decision waits
  // for it; it comes back to r2 when she has gone on (controller-escape-back), and the plan goes
  // on from there. 7 s of violation (47 s when it could only leave for r1).
  EpisodeOptions o = recognized_row("A1", ControllerKind::human_aware, 15887075902813844228ULL);
  const Lived r = run(o);
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_EQ(r.result.success_degree, 1.0);
  EXPECT_LT(r.result.constraint_violation_seconds, 15);
  const Escapes e = escapes_of(r);
  ASSERT_EQ(e.escapes.size(), 1u);
  EXPECT_EQ(e.escapes[0]->detail("to"), "dock");
  EXPECT_EQ(e.back, 1u);
  for (const sim::Event& ev : r.events)
    if (ev.kind == "controller-escape-back") {
      EXPECT_EQ(ev.detail("room"), e.escapes[0]->detail("from"));
      EXPECT_GT(ev.time, e.escapes[0]->time);
    }
}

/// A sweep row of two-robots-recognized.yaml (`cohabit sweep ... --noise N --sigma S`).
Lived recognized_sweep_row(const std::string& agenda, double sigma, double noise, std::uint64_t seed) {
  static const Scenario s = load("scenarios/three-rooms/two-robots-recognized.yaml");
  EpisodeOptions o = options(agenda);
  o.sigma = sigma;
  o.noise = noise;
  o.seed = seed;
  return run(o, s);
}

/// The first event of `kind`, or nullptr.
const sim::Event* first_of(const Lived& r, const std::string& kind) {
  for (const sim::Event& e : r.events)
    if (e.kind == kind) return &e;
  return nullptr;
}

TEST(JointController, AMoveHeldForHerLongPastItsEndIsReplannedFromWhereTheRobotStands) {
  // A1, noise 1 (sweep row): the recognizer says she went to r3 when she stayed in r2, so the
  // plan has v1 cross r2 to the dock at minute 26. She stays in r2 to the end of the run: the
  // move held for her, and the run never ended (outcome `running` at minute 82, v1 holding).
  // Five minutes past the move's planned end it asks for a plan with v1 idle in r1: that plan
  // keeps it there (0.8, the dock out of reach), and the run ends with it at minute 52.
  const Lived r = recognized_sweep_row("A1", 0.2, 1, 3067392372329977602ULL);
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_DOUBLE_EQ(r.result.success_degree, 0.8);
  EXPECT_EQ(r.result.constraint_violation_seconds, 0);
  const sim::Event* held = first_of(r, "controller-hold");
  const sim::Event* given_up = first_of(r, "controller-hold-given-up");
  ASSERT_NE(held, nullptr);
  ASSERT_NE(given_up, nullptr);
  EXPECT_EQ(given_up->detail("robot"), "v1");
  EXPECT_EQ(given_up->detail("action"), "robot-move(v1,r2)");
  EXPECT_EQ(given_up->detail("human_room"), "r2");
  // At the planned end (minute 28) plus the five minutes, on the hold's 10 s beat.
  EXPECT_GE(given_up->time, 33 * 60'000);
  EXPECT_LT(given_up->time, 33 * 60'000 + 10'000);
  const sim::Event* replan = first_of(r, "replan");
  ASSERT_NE(replan, nullptr);
  bool human_in_the_way = false;
  for (const sim::Event& e : r.events)
    human_in_the_way = human_in_the_way || (e.kind == "replan" && e.time == given_up->time &&
                                            e.detail("reason") == "human-in-the-way");
  EXPECT_TRUE(human_in_the_way);
  EXPECT_LE(r.events.back().time, 53 * 60'000);
}

TEST(JointController, ARobotAwayForHerLongPastItsEndIsReplannedFromWhereItWaits) {
  // A1, sigma 0.4, noise 2 (sweep row): v2 leaves r2 for the dock as she comes in, its clean
  // done; she stays in r2, so it never came back and the decision waited for it to the end of
  // the run (`running`). Five minutes past its action's end it asks for a plan from the dock.
  const Lived r = recognized_sweep_row("A1", 0.4, 2, 4876404529467631938ULL);
  EXPECT_EQ(r.result.outcome, RunOutcome::success);
  EXPECT_DOUBLE_EQ(r.result.success_degree, 0.8);
  const sim::Event* away = first_of(r, "controller-away-given-up");
  ASSERT_NE(away, nullptr);
  EXPECT_EQ(away->detail("robot"), "v2");
  EXPECT_EQ(away->detail("human_room"), "r2");
  EXPECT_LE(r.events.back().time, 53 * 60'000);
}

TEST(JointController, RecognizedEndsAreWaitedFor) {
  // The HMM reports her moves minutes after them: the robots wait for the report rather than
  // give up on the plan.
  EpisodeOptions o = options("A2");
  o.recognizer = RecognizerConfig::Kind::hmm;
  const Lived r = run(o);
  EXPECT_EQ(r.result.success_degree, 1.0);
  bool waited = false;
  for (const sim::Event& e : r.events) waited = waited || e.kind == "controller-wait-for-recognition";
  EXPECT_TRUE(waited);
}

TEST(JointController, BlindControllersAndTheOracleRunToo) {
  for (const ControllerKind kind : {ControllerKind::no_monitor, ControllerKind::conformant, ControllerKind::oracle}) {
    const Lived r = run(options("A2", kind));
    EXPECT_EQ(r.result.success_degree, 1.0) << to_string(kind);
    EXPECT_EQ(r.result.constraint_violation_seconds, 0) << to_string(kind);
  }
  EXPECT_THROW(Episode(two_robots(), options("A2", ControllerKind::reactive)), EpisodeError);
}

TEST(JointController, RefusesWhatItCannotRun) {
  const Scenario& s = two_robots();
  sim::HomeSim home(s.plan, make_home_sim_def(s.problem, s.plan, s.def));
  planner::Search search(s.problem, planner::SearchOptions{});
  search.solve();
  const planner::Policy policy = planner::extract_policy(search);
  // A home with one robot body for a problem of two.
  sim::HomeSim one(s.plan, sim::HomeSimDef{});
  EXPECT_THROW(JointController(search, policy, one), std::invalid_argument);
}

TEST(JointController, TheMappingReadsEachRobot) {
  const Scenario& s = two_robots();
  sim::HomeSim home(s.plan, make_home_sim_def(s.problem, s.plan, s.def));
  ASSERT_EQ(home.robot_count(), 2u);
  EXPECT_EQ(home.robot(1).name(), "v2");
  const std::vector<planner::Value> defaults = s.problem.initial_states.front().values;
  auto robot_in = [&](const std::string& v) {
    const std::vector<planner::Value> state = planner_state(s.problem, home, s.def.mapping, defaults);
    for (std::size_t i = 0; i < s.problem.slots.size(); ++i)
      if (s.problem.slots[i].name == "robot-in(" + v + ")") return s.problem.slot_value_name(static_cast<planner::SlotId>(i), state[i]);
    return std::string("?");
  };
  EXPECT_EQ(robot_in("v1"), "dock");
  EXPECT_EQ(robot_in("v2"), "dock") << "in its own bay";
  home.world().place(sim::Agent::robot_number(1), {6, 2});
  EXPECT_EQ(robot_in("v2"), "r2");
  EXPECT_EQ(robot_in("v1"), "dock");
  home.world().place(sim::Agent::robot_number(0), {2, 2});
  EXPECT_EQ(robot_in("v1"), "r1");
  home.world().place(sim::Agent::robot_number(1), *sim::dock_bay(s.plan, 1));
  EXPECT_EQ(robot_in("v2"), "dock");
}

TEST(JointController, BaysStandBesideTheDockInItsRoom) {
  const sim::FloorPlan& plan = two_robots().plan;
  const sim::Vec2 dock = plan.dock->position;
  std::vector<sim::Vec2> bays;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto bay = sim::dock_bay(plan, k);
    if (!bay) break;
    EXPECT_EQ(sim::room_name_at(plan, *bay), "r2");
    for (const sim::Vec2& other : bays) EXPECT_GE(sim::distance(*bay, other), 0.34);
    bays.push_back(*bay);
  }
  ASSERT_GE(bays.size(), 2u);
  EXPECT_EQ(bays[0], dock);
  EXPECT_NEAR(sim::distance(bays[1], dock), sim::kDockBaySpacing, 1e-9);
  sim::FloorPlan none = plan;
  none.dock.reset();
  EXPECT_FALSE(sim::dock_bay(none, 1).has_value());
}

TEST(JointController, TwoRobotsStartingInOneRoomAreRefused) {
  Scenario s = two_robots();
  // Both robots start in r1 instead of the dock.
  for (std::size_t i = 0; i < s.problem.slots.size(); ++i)
    if (s.problem.slots[i].name.rfind("robot-in(", 0) == 0)
      s.problem.initial_states.front().values[i] = find_object(s.problem, "r1");
  try {
    (void)robot_starts(s.problem, s.plan, s.def.mapping);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("robots v1 and v2 start at the same place"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cohabit::executor
