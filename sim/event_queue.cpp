#include "sim/event_queue.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace cohabit::sim {

bool EventQueue::runs_after(const Entry& a, const Entry& b) noexcept {
  if (a.time != b.time) return a.time > b.time;
  return a.seq > b.seq;
}

EventHandle EventQueue::schedule(SimTime delay, std::function<void()> fn) {
  if (delay < 0) {
    throw std::logic_error("EventQueue::schedule: negative delay " + std::to_string(delay));
  }
  return schedule_at(now_ + delay, std::move(fn));
}

EventHandle EventQueue::schedule_at(SimTime t, std::function<void()> fn) {
  if (t < now_) {
    throw std::logic_error("EventQueue::schedule_at: time " + std::to_string(t) +
                           " is before now " + std::to_string(now_));
  }
  if (!fn) {
    throw std::invalid_argument("EventQueue::schedule_at: empty callback");
  }
  const std::uint64_t seq = next_seq_++;
  heap_.push_back(Entry{t, seq, std::move(fn)});
  std::push_heap(heap_.begin(), heap_.end(), runs_after);
  live_.insert(seq);
  return EventHandle{seq};
}

bool EventQueue::cancel(EventHandle handle) {
  if (!handle.valid() || live_.erase(handle.id) == 0) return false;
  maybe_compact();
  return true;
}

bool EventQueue::step() {
  drop_cancelled_top();
  if (heap_.empty()) return false;
  std::pop_heap(heap_.begin(), heap_.end(), runs_after);
  Entry entry = std::move(heap_.back());
  heap_.pop_back();
  live_.erase(entry.seq);
  now_ = entry.time;
  entry.fn();  // may schedule or cancel further events
  return true;
}

void EventQueue::run_until(SimTime t) {
  if (t < now_) {
    throw std::logic_error("EventQueue::run_until: time " + std::to_string(t) +
                           " is before now " + std::to_string(now_));
  }
  for (;;) {
    drop_cancelled_top();
    if (heap_.empty() || heap_.front().time > t) break;
    step();
  }
  now_ = t;
}

void EventQueue::drop_cancelled_top() {
  while (!heap_.empty() && !live_.contains(heap_.front().seq)) {
    std::pop_heap(heap_.begin(), heap_.end(), runs_after);
    heap_.pop_back();
  }
}

void EventQueue::maybe_compact() {
  // Keep memory proportional to the pending events under heavy cancellation.
  if (heap_.size() < 64 || heap_.size() < 2 * live_.size()) return;
  std::erase_if(heap_, [this](const Entry& e) { return !live_.contains(e.seq); });
  std::make_heap(heap_.begin(), heap_.end(), runs_after);
}

}  // namespace cohabit::sim
