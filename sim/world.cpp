#include "sim/world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace cohabit::sim {

namespace {

// Collision categories.
constexpr std::uint16_t kWallBits = 0x0001;
constexpr std::uint16_t kRobotBits = 0x0002;
constexpr std::uint16_t kHumanBits = 0x0004;
constexpr std::uint16_t kRobotSensorBits = 0x0008;

// Fixture user data, to recognise the agents in contact callbacks: the human's tag, and a
// robot's is kRobotTag plus its number (the first robot's is kRobotTag).
constexpr std::uintptr_t kHumanTag = 2;
constexpr std::uintptr_t kRobotTag = 1;
constexpr std::uintptr_t kMoreRobotsTag = 3;  // robot k >= 1: kMoreRobotsTag + k - 1

std::uintptr_t robot_tag(std::size_t k) noexcept { return k == 0 ? kRobotTag : kMoreRobotsTag + k - 1; }
/// The robot number of a tag, or -1 for the human's or a wall's (0).
long robot_of_tag(std::uintptr_t tag) noexcept {
  if (tag == kRobotTag) return 0;
  if (tag >= kMoreRobotsTag) return static_cast<long>(tag - kMoreRobotsTag) + 1;
  return -1;
}

/// A waypoint closer than this (metres) to the agent's centre is reached.
constexpr double kArriveTolerance = 1e-3;

/// A step gets the agent closer to its waypoint by at least this fraction of
/// its nominal stride, or it counts toward stalling.
constexpr double kProgressFraction = 0.25;

constexpr int kVelocityIterations = 8;
constexpr int kPositionIterations = 3;

b2Vec2 to_b2(Vec2 v) noexcept { return {static_cast<float>(v.x), static_cast<float>(v.y)}; }
Vec2 from_b2(const b2Vec2& v) noexcept { return {v.x, v.y}; }

/// Adds wall segment `s` to the static `body`.
void add_wall(b2Body* body, const Segment& s) {
  b2EdgeShape edge;
  edge.SetTwoSided(to_b2(s.a), to_b2(s.b));
  b2FixtureDef fd;
  fd.shape = &edge;
  fd.friction = 0.0f;
  fd.filter.categoryBits = kWallBits;
  body->CreateFixture(&fd);
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("World: " + what);
}

}  // namespace

/// Notes the robot of every robot-human begin-contact event during a Box2D step (robot-robot
/// contacts are only physics).
class World::Listener : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override {
    const std::uintptr_t a = contact->GetFixtureA()->GetUserData().pointer;
    const std::uintptr_t b = contact->GetFixtureB()->GetUserData().pointer;
    if (b == kHumanTag && robot_of_tag(a) >= 0) begun.push_back(static_cast<std::size_t>(robot_of_tag(a)));
    else if (a == kHumanTag && robot_of_tag(b) >= 0) begun.push_back(static_cast<std::size_t>(robot_of_tag(b)));
  }
  std::vector<std::size_t> begun;  // robot numbers, in callback order
};

std::string to_string(Agent agent) {
  if (!agent.is_robot()) return "human";
  return agent.number == 0 ? "robot" : "robot " + std::to_string(agent.number + 1);
}

WorldDef default_world_def(const FloorPlan& plan) {
  WorldDef def;
  if (!plan.rooms.empty()) {
    def.human.start = interior_point(plan.rooms.front().outline);
    def.robot.start = interior_point(plan.rooms.back().outline);
  }
  if (plan.dock) def.robot.start = plan.dock->position;
  return def;
}

World::World(const FloorPlan& plan, const WorldDef& def)
    : def_(def),
      walls_(sim::walls(plan)),
      world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      listener_(std::make_unique<Listener>()) {
  require(def_.step_ms > 0, "step_ms must be positive");
  require(def_.stall_ms > 0, "stall_ms must be positive");
  require(robot_count() <= kMaxRobots, "at most " + std::to_string(kMaxRobots) + " robots, got " +
                                          std::to_string(robot_count()));
  for (std::size_t k = 0; k < robot_count(); ++k) agents_.push_back(Agent::robot_number(k));
  agents_.push_back(Agent::human);
  for (const Agent agent : agents_) {
    const AgentDef* a = &agent_def(agent);
    require(is_finite(a->start) && std::isfinite(a->heading), "agent start must be finite");
    require(std::isfinite(a->radius) && a->radius > 0.0, "agent radius must be positive");
    require(std::isfinite(a->speed) && a->speed > 0.0, "agent speed must be positive");
    require(std::isfinite(a->mass) && a->mass > 0.0, "agent mass must be positive");
  }
  movers_.resize(robot_count() + 1);
  world_->SetContactListener(listener_.get());
  b2BodyDef ground_def;
  b2Body* ground = world_->CreateBody(&ground_def);
  for (const Segment& s : walls_) add_wall(ground, s);
  // Bodies in slot order (the first robot, the human, the other robots): a one-robot world is
  // built exactly as it always was.
  std::vector<Agent> by_slot = agents();
  std::sort(by_slot.begin(), by_slot.end(), [](Agent x, Agent y) { return slot(x) < slot(y); });
  for (const Agent a : by_slot) {
    Mover& m = mover(a);
    m.body = make_body(a);
    m.heading = agent_def(a).heading;
    m.speed = agent_def(a).speed;
    m.last = position(a);
  }
}

World::~World() = default;

b2Body* World::make_body(Agent agent) {
  const AgentDef& ad = agent_def(agent);
  const bool robot = agent.is_robot();
  const std::uintptr_t tag = robot ? robot_tag(agent.number) : kHumanTag;
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = to_b2(ad.start);
  bd.fixedRotation = true;
  bd.allowSleep = false;
  b2Body* body = world_->CreateBody(&bd);

  b2CircleShape disc;
  disc.m_radius = static_cast<float>(ad.radius);
  b2FixtureDef fd;
  fd.shape = &disc;
  fd.density = static_cast<float>(ad.mass / (std::numbers::pi * ad.radius * ad.radius));
  fd.friction = 0.0f;
  fd.restitution = 0.0f;
  fd.userData.pointer = tag;
  const std::uint16_t other = robot ? kHumanBits : kRobotBits;
  fd.filter.categoryBits = robot ? kRobotBits : kHumanBits;
  fd.filter.maskBits = kWallBits | (def_.agents_collide ? other : std::uint16_t{0});
  if (robot) fd.filter.maskBits |= kRobotBits;  // robots always stop each other
  if (!robot && !def_.agents_collide) fd.filter.maskBits |= kRobotSensorBits;
  body->CreateFixture(&fd);

  if (robot && !def_.agents_collide) {
    // Overlap with the human is still reported, without a collision response.
    b2FixtureDef sensor;
    sensor.shape = &disc;
    sensor.isSensor = true;
    sensor.density = 0.0f;
    sensor.userData.pointer = tag;
    sensor.filter.categoryBits = kRobotSensorBits;
    sensor.filter.maskBits = kHumanBits;
    body->CreateFixture(&sensor);
  }
  return body;
}

int World::close_passage(Segment opening) {
  b2BodyDef bd;
  b2Body* body = world_->CreateBody(&bd);
  add_wall(body, opening);
  passages_.push_back(body);
  return static_cast<int>(passages_.size()) - 1;
}

void World::open_passage(int id) {
  if (id < 0 || static_cast<std::size_t>(id) >= passages_.size()) return;
  b2Body*& body = passages_[static_cast<std::size_t>(id)];
  if (body == nullptr) return;
  world_->DestroyBody(body);
  body = nullptr;
}

void World::move_along(Agent agent, std::vector<Vec2> waypoints, std::optional<double> speed) {
  const double v = speed.value_or(agent_def(agent).speed);
  require(std::isfinite(v) && v > 0.0, "speed must be positive, got " + format_number(v));
  for (const Vec2& w : waypoints) require(is_finite(w), "waypoints must be finite points");
  Mover& m = mover(agent);
  m.route = std::move(waypoints);
  m.next = 0;
  m.speed = v;
  m.stalled_ms = 0;
  if (m.route.empty()) stop(agent);
}

void World::stop(Agent agent) {
  Mover& m = mover(agent);
  m.route.clear();
  m.next = 0;
  m.stalled_ms = 0;
  m.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
}

void World::place(Agent agent, Vec2 position) {
  require(is_finite(position), "place: position must be finite");
  stop(agent);
  Mover& m = mover(agent);
  m.body->SetTransform(to_b2(position), 0.0f);
  m.last = this->position(agent);
}

bool World::moving() const noexcept {
  return std::any_of(movers_.begin(), movers_.end(), [](const Mover& m) { return !m.route.empty(); });
}

bool World::moving(Agent agent) const noexcept { return !mover(agent).route.empty(); }

Vec2 World::position(Agent agent) const { return from_b2(mover(agent).body->GetPosition()); }

double World::heading(Agent agent) const noexcept { return mover(agent).heading; }

double World::distance_travelled(Agent agent) const noexcept { return mover(agent).travelled; }

double World::radius(Agent agent) const noexcept { return agent_def(agent).radius; }

std::vector<Arrival> World::take_arrivals() { return std::exchange(arrivals_, {}); }

std::vector<Contact> World::take_contacts() { return std::exchange(contacts_, {}); }

void World::step(SimTime dt_ms) {
  require(dt_ms > 0, "step: dt_ms must be positive, got " + std::to_string(dt_ms));
  while (dt_ms > 0) {
    const SimTime h = std::min(dt_ms, def_.step_ms);
    physics_step(h);
    dt_ms -= h;
  }
}

void World::steer(Agent agent, double h) {
  Mover& m = mover(agent);
  const Vec2 p = position(agent);
  while (m.next < m.route.size() && distance(p, m.route[m.next]) <= kArriveTolerance) ++m.next;
  if (m.next >= m.route.size()) {
    m.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    return;
  }
  const Vec2 d = m.route[m.next] - p;
  const double dist = length(d);
  const double v = std::min(m.speed, dist / h);  // land on the waypoint, do not overshoot
  m.heading = std::atan2(d.y, d.x);
  m.body->SetLinearVelocity(to_b2(d * (v / dist)));
}

void World::advance(Agent agent, SimTime h_ms) {
  Mover& m = mover(agent);
  const Vec2 p = position(agent);
  m.travelled += distance(m.last, p);
  if (m.route.empty()) {
    m.last = p;
    return;
  }
  const std::size_t target = m.next;
  const bool had_target = target < m.route.size();
  const double before = had_target ? distance(m.last, m.route[target]) : 0.0;
  m.last = p;
  while (m.next < m.route.size() && distance(p, m.route[m.next]) <= kArriveTolerance) ++m.next;
  const bool finished = m.next >= m.route.size();
  if (!finished) {
    const double stride = m.speed * static_cast<double>(h_ms) / 1000.0;
    const bool progressed =
        m.next != target || before - distance(p, m.route[m.next]) >= kProgressFraction * stride;
    m.stalled_ms = progressed ? 0 : m.stalled_ms + h_ms;
    if (m.stalled_ms < def_.stall_ms) return;
  }
  arrivals_.push_back(Arrival{agent, elapsed_ms_, p, finished});
  stop(agent);
}

void World::physics_step(SimTime h_ms) {
  const double h = static_cast<double>(h_ms) / 1000.0;
  for (const Agent a : agents_) {
    if (moving(a)) {
      steer(a, h);
    } else {
      mover(a).body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    }
  }
  world_->Step(static_cast<float>(h), kVelocityIterations, kPositionIterations);
  elapsed_ms_ += h_ms;
  std::stable_sort(listener_->begun.begin(), listener_->begun.end());
  for (const std::size_t k : listener_->begun) {
    const Agent r = Agent::robot_number(k);
    contacts_.push_back(Contact{elapsed_ms_, position(r), position(Agent::human), r});
    ++contact_count_;
  }
  listener_->begun.clear();
  for (const Agent a : agents_) advance(a, h_ms);
}

}  // namespace cohabit::sim
