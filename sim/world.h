// The physical home: a Box2D world with the walls of a floor plan, the robots and a human.
//
// Walls (sim/floor_plan.h walls()) become two-sided static edge shapes. Each robot (radius
// 0.17 m) and the human (radius 0.25 m) are dynamic discs with fixed rotation. The first robot
// is WorldDef::robot; WorldDef::more_robots adds others (several robots, docs/planner.md D6),
// each a body of its own that the walls, the human (as agents_collide says) and every other
// robot stop. Motion is kinematic in style: move_along() gives an agent a list of waypoints
// (usually a Navigator path) and a speed; before each physics step the agent's velocity is set
// toward its next waypoint (slowing to land exactly on it), and Box2D only resolves contacts with
// walls and with the other agents. An agent whose waypoints are used up stops; one that makes no
// progress for WorldDef::stall_ms (blocked by a wall or another agent) gives up and stops too.
//
// Time: step(dt) advances the world by dt simulated milliseconds in physics
// steps of WorldDef::step_ms (50 ms). The caller schedules step() on the
// EventQueue only while moving() is true:
//
//   void tick() { world.step(50); handle(world.take_arrivals());
//                 if (world.moving()) queue.schedule(50, tick); }
//
// Nothing is called back from inside Box2D: arrivals and robot-human contacts
// (Box2D begin-contact events) are buffered during a step and collected with
// take_arrivals() and take_contacts() afterwards. The world is deterministic:
// the same plan, definition and calls give bitwise identical positions. A world with one robot
// builds, steps and reports exactly as before the other robots existed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/event_queue.h"
#include "sim/floor_plan.h"
#include "sim/geometry.h"

class b2Body;
class b2World;

namespace cohabit::sim {

/// A body of the simulation: the human, or one of the robots by its number in declaration order
/// (`Agent::robot` is the first, the robot of a one-robot home).
struct Agent {
  enum class Kind : std::uint8_t { robot, human };
  Kind kind = Kind::robot;
  std::uint16_t number = 0;  ///< which robot, 0 for the first (always 0 for the human)

  static const Agent robot;  ///< the first robot
  static const Agent human;  ///< the human
  /// Robot number `k` (0 is Agent::robot).
  [[nodiscard]] static constexpr Agent robot_number(std::size_t k) noexcept {
    return Agent{Kind::robot, static_cast<std::uint16_t>(k)};
  }
  [[nodiscard]] constexpr bool is_robot() const noexcept { return kind == Kind::robot; }
  friend constexpr bool operator==(Agent, Agent) noexcept = default;
};
inline constexpr Agent Agent::robot{Agent::Kind::robot, 0};
inline constexpr Agent Agent::human{Agent::Kind::human, 0};

/// "robot" (the first robot), "robot 2", ... or "human".
[[nodiscard]] std::string to_string(Agent agent);

/// How one agent is built.
struct AgentDef {
  Vec2 start;           ///< initial position, metres
  double heading = 0;   ///< initial heading, radians counter-clockwise from +x
  double radius = 0.2;  ///< disc radius, metres
  double speed = 0.5;   ///< default speed along waypoints, m/s
  double mass = 10.0;   ///< kilograms; decides who pushes whom
};

/// How a World is built. Start from default_world_def(plan).
struct WorldDef {
  /// The robot: a 0.17 m disc moving at 0.3 m/s.
  AgentDef robot{{0.0, 0.0}, 0.0, 0.17, 0.3, 4.0};
  /// The human: a 0.25 m disc moving at 1.0 m/s.
  AgentDef human{{0.0, 0.0}, 0.0, 0.25, 1.0, 70.0};
  /// The robots after the first (Agent::robot_number(1), 2, ...), in order; none by default. At
  /// most kMaxRobots robots in all.
  std::vector<AgentDef> more_robots;
  /// Length of one physics step, milliseconds.
  SimTime step_ms = 50;
  /// If true the discs push each other; if false they pass through each
  /// other (contacts are still reported).
  bool agents_collide = true;
  /// An agent that gets no closer to its next waypoint for this long stops
  /// and reports an arrival with reached == false.
  SimTime stall_ms = 3000;
};

/// The most robots a world holds (the planner's limit, docs/planner.md D6).
inline constexpr std::size_t kMaxRobots = 64;

/// The default definition for a plan: the robot at the dock (or the centroid
/// of the first room if there is no dock), the human at the centroid of the
/// first room.
[[nodiscard]] WorldDef default_world_def(const FloorPlan& plan);

/// An agent finished its waypoints (or gave up).
struct Arrival {
  Agent agent = Agent::robot;  ///< who
  SimTime time_ms = 0;         ///< world time (elapsed_ms()) at the end of the step
  Vec2 position;               ///< where it stopped
  bool reached = true;         ///< false if it stalled before the last waypoint
};

/// A robot and the human started touching.
struct Contact {
  SimTime time_ms = 0;  ///< world time at the end of the step
  Vec2 robot;           ///< robot position then
  Vec2 human;           ///< human position then
  Agent who = Agent::robot;  ///< which robot
};

/// Box2D world of one floor plan with its robots and a human.
class World {
 public:
  /// Builds the walls of `plan` and places every agent at its start. Throws
  /// std::invalid_argument for a definition out of range (a start or heading not finite, a
  /// radius, speed or mass not positive, more than kMaxRobots robots).
  explicit World(const FloorPlan& plan, const WorldDef& def);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Sends `agent` through `waypoints` in order at `speed` m/s (default: its
  /// AgentDef speed), replacing any current route. An empty list stops it.
  /// Throws std::invalid_argument for a speed that is not positive and finite
  /// or a waypoint that is not finite.
  void move_along(Agent agent, std::vector<Vec2> waypoints, std::optional<double> speed = {});

  /// Stops `agent` where it is; no arrival is reported.
  void stop(Agent agent);

  /// Puts `agent` at `position` (stopped, heading kept).
  void place(Agent agent, Vec2 position);

  /// True while some agent has waypoints left.
  [[nodiscard]] bool moving() const noexcept;

  /// True while `agent` has waypoints left.
  [[nodiscard]] bool moving(Agent agent) const noexcept;

  /// Advances by `dt_ms` milliseconds in physics steps of at most step_ms
  /// (the last one shorter if dt_ms is not a multiple). Throws
  /// std::invalid_argument if dt_ms <= 0.
  void step(SimTime dt_ms);

  /// Arrivals since the last call, in order of time; within a step the robots in order, then the
  /// human.
  [[nodiscard]] std::vector<Arrival> take_arrivals();

  /// Robot-human contacts begun since the last call, in order of time (within a step, by robot).
  [[nodiscard]] std::vector<Contact> take_contacts();

  /// Robot-human contacts begun since construction.
  [[nodiscard]] std::size_t contact_count() const noexcept { return contact_count_; }

  /// Current position of the agent's centre, metres.
  [[nodiscard]] Vec2 position(Agent agent) const;

  /// Direction of the agent's last commanded motion, radians CCW from +x.
  [[nodiscard]] double heading(Agent agent) const noexcept;

  /// Metres the agent's centre has moved since construction (pushes included).
  [[nodiscard]] double distance_travelled(Agent agent) const noexcept;

  /// Disc radius of the agent, metres.
  [[nodiscard]] double radius(Agent agent) const noexcept;

  /// Simulated milliseconds advanced by step() so far.
  [[nodiscard]] SimTime elapsed_ms() const noexcept { return elapsed_ms_; }

  /// The physics step length, milliseconds.
  [[nodiscard]] SimTime step_ms() const noexcept { return def_.step_ms; }

  /// An agent's definition (radius, speed, ...); `agent` must be one of this world's.
  [[nodiscard]] const AgentDef& agent_def(Agent agent) const noexcept {
    if (!agent.is_robot()) return def_.human;
    return agent.number == 0 ? def_.robot : def_.more_robots[agent.number - 1u];
  }

  /// A dense index of an agent, 0 .. robot_count(): the first robot, the human, then the other
  /// robots (so that a one-robot world builds its bodies in the order it always has).
  [[nodiscard]] static std::size_t slot(Agent agent) noexcept {
    return agent.is_robot() ? (agent.number == 0 ? 0 : agent.number + 1u) : 1;
  }
  /// Every agent, the robots in order, then the human: the order of arrivals and contacts.
  [[nodiscard]] const std::vector<Agent>& agents() const noexcept { return agents_; }

  /// The number of robots (1 + WorldDef::more_robots).
  [[nodiscard]] std::size_t robot_count() const noexcept { return 1 + def_.more_robots.size(); }

  /// Puts a wall across `opening` (a door's opening: an injected fault closes it) and returns its
  /// id for open_passage(); an agent already going through is stopped there and stalls.
  int close_passage(Segment opening);
  /// Takes away the wall close_passage() returned `id` for (an unknown id is ignored).
  void open_passage(int id);

  /// The wall segments the world was built from.
  [[nodiscard]] const std::vector<Segment>& walls() const noexcept { return walls_; }

 private:
  struct Mover {
    b2Body* body = nullptr;
    std::vector<Vec2> route;
    std::size_t next = 0;  // index of the waypoint being approached
    double speed = 0.0;
    double heading = 0.0;
    double travelled = 0.0;
    SimTime stalled_ms = 0;
    Vec2 last;  // position at the end of the previous step
  };
  class Listener;

  Mover& mover(Agent agent) noexcept { return movers_[slot(agent)]; }
  const Mover& mover(Agent agent) const noexcept { return movers_[slot(agent)]; }
  /// Builds one agent's body (solid disc, plus a sensor when discs do not collide).
  b2Body* make_body(Agent agent);

  /// Sets the agent's velocity toward its next waypoint for a step of h seconds.
  void steer(Agent agent, double h);

  /// After a step of h_ms: distance, waypoint progress, arrival, stall.
  void advance(Agent agent, SimTime h_ms);

  /// One Box2D step of h_ms milliseconds.
  void physics_step(SimTime h_ms);

  WorldDef def_;
  std::vector<Segment> walls_;
  std::unique_ptr<b2World> world_;
  std::unique_ptr<Listener> listener_;
  std::vector<Agent> agents_;  // agents(), fixed at construction: read every physics step
  std::vector<Mover> movers_;  // by slot()
  SimTime elapsed_ms_ = 0;
  std::vector<Arrival> arrivals_;
  std::vector<Contact> contacts_;
  std::size_t contact_count_ = 0;
  std::vector<b2Body*> passages_;  // by close_passage() id; nullptr once opened
};

}  // namespace cohabit::sim
