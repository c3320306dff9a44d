#include "sim/human.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace cohabit::sim {

namespace {
constexpr int kMaxAttempts = 4;         // the first walk and three re-plans
constexpr SimTime kRetryDelayMs = 1000;  // wait after being blocked
constexpr SimTime kMinDurationMs = 1000;
constexpr SimTime kDoorRetryMs = 10'000;  // looking again at a closed door
}  // namespace

std::optional<PlaceSpot> standing_spot(const FloorPlan& plan, std::string_view place, double radius) {
  std::optional<PlaceSpot> spot = resolve_place(plan, place);
  // Rooms are entered at their interior point, far from walls; an item's centre may lie closer
  // to a wall than the human's radius (a sink on the wall).
  if (spot && spot->room >= 0 && static_cast<std::size_t>(spot->room) < plan.rooms.size() &&
      room_index(plan, place) < 0)
    spot->at = clear_of_outline(plan.rooms[static_cast<std::size_t>(spot->room)].outline, spot->at, radius + kWallStandOff);
  return spot;
}

Human::Human(SimContext ctx, RngStreams& rng, std::vector<Activity> agenda,
             DurationModel durations)
    : ctx_(ctx), rng_(rng.stream("human")), agenda_(std::move(agenda)), durations_(durations) {
  if (durations_.kind == DurationModel::Kind::normal &&
      !(durations_.relative_sigma >= 0.0 && durations_.relative_sigma <= kMaxRelativeSigma))
    throw std::invalid_argument("Human: the relative sigma must be a number from 0 to " +
                                format_number(kMaxRelativeSigma) + ", got " + format_number(durations_.relative_sigma));
  for (const Activity& a : agenda_)
    if (a.duration < 0 || a.duration > kMaxActivityMs)
      throw std::invalid_argument("Human: the duration of '" + a.name + "' must be from 0 to " +
                                  std::to_string(kMaxActivityMs) + " ms, got " + std::to_string(a.duration));
  // Drawn up front, in agenda order, from a stream nothing else reads: the same values the
  // activities would draw as they start, and known in advance to whoever is told the truth.
  for (const Activity& a : agenda_) drawn_.push_back(draw_duration(a));
}

void Human::start() {
  if (started_) throw std::logic_error("Human::start: already started");
  started_ = true;
  index_ = 0;
  begin_next();
}

void Human::begin_next() {
  if (index_ >= agenda_.size()) {
    ctx_.log.record(ctx_.queue.now(), "agenda-done", "human");
    return;
  }
  attempts_ = 0;
  extra_ms_ = 0;
  walk_start_ = ctx_.queue.now();
  const Activity& a = agenda_[index_];
  const std::optional<PlaceSpot> spot = standing_spot(ctx_.plan, a.place, ctx_.world.radius(Agent::human));
  if (spot) {
    target_ = *spot;
  } else {  // unknown place: do it where the human is
    const Vec2 here = ctx_.world.position(Agent::human);
    target_ = {here, room_at(ctx_.plan, here)};
  }
  walk();
}

void Human::walk() {
  ++attempts_;
  const Activity& a = agenda_[index_];
  const Vec2 here = ctx_.world.position(Agent::human);
  const std::optional<Path> path = ctx_.nav.plan(here, target_.at);
  Event& e = ctx_.log.record(ctx_.queue.now(), "human-walk-start", "human");
  e.with("activity", a.name).with("place", a.place).with("from", room_name_at(ctx_.plan, here));
  if (!path) {
    e.with("route", "none");
    if (ctx_.nav.any_door_closed()) {
      // A closed door is in the way: she waits for it rather than do the activity elsewhere.
      --attempts_;
      ctx_.log.record(ctx_.queue.now(), "human-blocked", "human")
          .with("activity", a.name)
          .with("room", room_name_at(ctx_.plan, here))
          .with("door-closed", true);
      ctx_.queue.schedule(kDoorRetryMs, [this] { walk(); });
      return;
    }
    perform(false);
    return;
  }
  e.with("length", path->length);
  ctx_.motion.move(Agent::human, path->waypoints, [this](const Arrival& arr) { arrived(arr); });
}

void Human::arrived(const Arrival& a) {
  if (!a.reached && attempts_ < kMaxAttempts) {
    ctx_.log.record(ctx_.queue.now(), "human-blocked", "human")
        .with("activity", agenda_[index_].name)
        .with("room", room_name_at(ctx_.plan, a.position));
    ctx_.queue.schedule(kRetryDelayMs, [this] { walk(); });
    return;
  }
  perform(a.reached);
}

void Human::perform(bool reached) {
  const Activity& a = agenda_[index_];
  const SimTime now = ctx_.queue.now();
  const Vec2 here = ctx_.world.position(Agent::human);
  room_ = reached && target_.room >= 0
              ? ctx_.plan.rooms[static_cast<std::size_t>(target_.room)].name
              : room_name_at(ctx_.plan, here);
  ctx_.log.record(now, "human-arrive", "human")
      .with("place", a.place)
      .with("room", room_)
      .with("reached", reached);
  SimTime actual = drawn_[index_];
  if (a.walk_within_duration) actual = std::max<SimTime>(0, actual - (now - walk_start_));
  actual += extra_ms_;
  performing_ = true;
  ctx_.state.human_activity = a.name;
  if (!a.appliance.empty()) ctx_.state.set_appliance(a.appliance, true);
  if (a.drink_request) ctx_.state.human_wants_drink = true;
  Event& e = ctx_.log.record(now, "activity-start", "human");
  e.with("name", a.name).with("room", room_).with("duration", actual);
  if (!a.appliance.empty()) e.with("appliance", a.appliance);
  if (a.drink_request) e.with("drink-request", true);
  actual_ms_ = actual;
  end_ms_ = now + actual;
  end_event_ = ctx_.queue.schedule(actual, [this, actual] { finish(actual); });
}

SimTime Human::linger(SimTime extra_ms) {
  if (!started_ || index_ >= agenda_.size()) throw std::logic_error("Human::linger: no activity under way");
  extra_ms_ += extra_ms;
  if (!performing_) return -1;
  ctx_.queue.cancel(end_event_);
  actual_ms_ += extra_ms;
  end_ms_ += extra_ms;
  end_event_ = ctx_.queue.schedule_at(end_ms_, [this, actual = actual_ms_] { finish(actual); });
  return end_ms_;
}

void Human::finish(SimTime actual) {
  const Activity& a = agenda_[index_];
  const SimTime now = ctx_.queue.now();
  performing_ = false;
  if (a.dirt != 0 && !room_.empty()) ctx_.state.add_dirt(room_, a.dirt);
  if (!a.appliance.empty()) ctx_.state.set_appliance(a.appliance, false);
  ctx_.state.human_activity.clear();
  Event& e = ctx_.log.record(now, "activity-end", "human");
  e.with("name", a.name).with("room", room_).with("duration", actual).with("observable", a.observable);
  if (a.dirt != 0) e.with("dirt", a.dirt);
  if (on_end_) on_end_(a, now);
  ++index_;
  begin_next();
}

SimTime Human::draw_duration(const Activity& a) {
  SimTime planned = a.duration;
  if (!a.choices.empty()) {
    // One uniform draw per uncertain activity only, so runs of fixed agendas draw as before.
    double u = uniform01(rng_);
    planned = a.choices.back().first;  // rounding at the top end
    for (const auto& [ms, p] : a.choices) {
      if (u < p) {
        planned = ms;
        break;
      }
      u -= p;
    }
  }
  if (durations_.kind == DurationModel::Kind::exact) return planned;
  const double d = static_cast<double>(planned);
  const double drawn = normal(rng_, d, durations_.relative_sigma * d);
  const double ms = std::round(drawn);
  if (!(ms >= static_cast<double>(kMinDurationMs))) return kMinDurationMs;  // NaN too
  // Far in the tail a draw could exceed what the clock holds; the conversion must not wrap.
  if (ms > static_cast<double>(kMaxActivityMs)) return kMaxActivityMs;
  return static_cast<SimTime>(ms);
}

}  // namespace cohabit::sim
