#include "sim/event_queue.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace cohabit::sim {
namespace {

TEST(EventQueue, StartsEmptyAtTimeZero) {
  EventQueue q;
  EXPECT_EQ(q.now(), 0);
  EXPECT_EQ(q.pending(), 0u);
  EXPECT_FALSE(q.step());
  EXPECT_EQ(q.now(), 0);
}

TEST(EventQueue, RunsEventsInTimeOrder) {
  EventQueue q;
  std::vector<int> order;
  q.schedule(30, [&] { order.push_back(30); });
  q.schedule(10, [&] { order.push_back(10); });
  q.schedule_at(20, [&] { order.push_back(20); });
  EXPECT_EQ(q.pending(), 3u);

  EXPECT_TRUE(q.step());
  EXPECT_EQ(q.now(), 10);
  EXPECT_TRUE(q.step());
  EXPECT_EQ(q.now(), 20);
  EXPECT_TRUE(q.step());
  EXPECT_EQ(q.now(), 30);
  EXPECT_FALSE(q.step());
  EXPECT_EQ(order, (std::vector<int>{10, 20, 30}));
  EXPECT_EQ(q.pending(), 0u);
}

TEST(EventQueue, EqualTimesRunInInsertionOrder) {
  EventQueue q;
  std::vector<int> order;
  for (int i = 0; i < 100; ++i) {
    q.schedule_at(5, [&order, i] { order.push_back(i); });
  }
  while (q.step()) {
  }
  ASSERT_EQ(order.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
}

TEST(EventQueue, CancelPreventsRunning) {
  EventQueue q;
  std::vector<int> order;
  q.schedule(1, [&] { order.push_back(1); });
  EventHandle h = q.schedule(2, [&] { order.push_back(2); });
  q.schedule(3, [&] { order.push_back(3); });

  EXPECT_TRUE(q.cancel(h));
  EXPECT_EQ(q.pending(), 2u);
  EXPECT_FALSE(q.cancel(h)) << "second cancel of the same event";
  while (q.step()) {
  }
  EXPECT_EQ(order, (std::vector<int>{1, 3}));
}

TEST(EventQueue, CancelAfterRunReturnsFalse) {
  EventQueue q;
  int runs = 0;
  EventHandle h = q.schedule(1, [&] { ++runs; });
  EXPECT_TRUE(q.step());
  EXPECT_EQ(runs, 1);
  EXPECT_FALSE(q.cancel(h));
  EXPECT_FALSE(q.cancel(EventHandle{}));
}

TEST(EventQueue, CancelEarliestThenStepRunsNext) {
  EventQueue q;
  int ran = 0;
  EventHandle first = q.schedule(1, [&] { ran = 1; });
  q.schedule(7, [&] { ran = 7; });
  EXPECT_TRUE(q.cancel(first));
  EXPECT_TRUE(q.step());
  EXPECT_EQ(ran, 7);
  EXPECT_EQ(q.now(), 7);
  EXPECT_FALSE(q.step());
}

TEST(EventQueue, ManyCancellationsKeepOrder) {
  EventQueue q;
  std::vector<EventHandle> handles;
  std::vector<int> order;
  for (int i = 0; i < 1000; ++i) {
    handles.push_back(q.schedule(1000 - i, [&order, i] { order.push_back(i); }));
  }
  for (int i = 0; i < 1000; ++i) {
    if (i % 10 != 0) {
      EXPECT_TRUE(q.cancel(handles[static_cast<std::size_t>(i)]));
    }
  }
  EXPECT_EQ(q.pending(), 100u);
  while (q.step()) {
  }
  ASSERT_EQ(order.size(), 100u);
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(order[k], 990 - 10 * static_cast<int>(k));
  }
}

TEST(EventQueue, SchedulingIntoThePastThrows) {
  EventQueue q;
  q.run_until(100);
  EXPECT_THROW(q.schedule_at(99, [] {}), std::logic_error);
  EXPECT_THROW(q.schedule(-1, [] {}), std::logic_error);
  EXPECT_NO_THROW(q.schedule_at(100, [] {}));
  EXPECT_EQ(q.pending(), 1u);
}

TEST(EventQueue, EmptyCallbackIsRejected) {
  EventQueue q;
  EXPECT_THROW(q.schedule(1, std::function<void()>{}), std::invalid_argument);
  EXPECT_EQ(q.pending(), 0u);
}

TEST(EventQueue, RunUntilRunsEventsAtOrBeforeTime) {
  EventQueue q;
  std::vector<SimTime> seen;
  for (SimTime t : {5, 10, 15}) {
    q.schedule_at(t, [&] { seen.push_back(q.now()); });
  }
  q.run_until(10);
  EXPECT_EQ(seen, (std::vector<SimTime>{5, 10}));
  EXPECT_EQ(q.now(), 10);
  EXPECT_EQ(q.pending(), 1u);

  q.run_until(12);  // no event in (10, 12]: time still advances
  EXPECT_EQ(q.now(), 12);
  EXPECT_EQ(seen.size(), 2u);

  q.run_until(100);
  EXPECT_EQ(seen, (std::vector<SimTime>{5, 10, 15}));
  EXPECT_EQ(q.now(), 100);
  EXPECT_EQ(q.pending(), 0u);
}

TEST(EventQueue, RunUntilIntoThePastThrows) {
  EventQueue q;
  q.run_until(50);
  EXPECT_THROW(q.run_until(49), std::logic_error);
  EXPECT_EQ(q.now(), 50);
}

TEST(EventQueue, EventsCanScheduleFurtherEvents) {
  EventQueue q;
  std::vector<SimTime> ticks;
  std::function<void()> tick = [&] {
    ticks.push_back(q.now());
    if (q.now() < 40) q.schedule(10, tick);
  };
  q.schedule(0, tick);
  q.run_until(25);
  EXPECT_EQ(ticks, (std::vector<SimTime>{0, 10, 20}));
  EXPECT_EQ(q.pending(), 1u);
  q.run_until(1000);
  EXPECT_EQ(ticks, (std::vector<SimTime>{0, 10, 20, 30, 40}));
}

TEST(EventQueue, ZeroDelayEventFromCallbackRunsAfterSameTimePeers) {
  EventQueue q;
  std::vector<int> order;
  q.schedule_at(5, [&] {
    order.push_back(1);
    q.schedule(0, [&] { order.push_back(3); });
  });
  q.schedule_at(5, [&] { order.push_back(2); });
  q.run_until(5);
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(q.now(), 5);
}

TEST(EventQueue, CallbackCanCancelLaterEvent) {
  EventQueue q;
  bool later_ran = false;
  EventHandle later = q.schedule(20, [&] { later_ran = true; });
  q.schedule(10, [&] { EXPECT_TRUE(q.cancel(later)); });
  q.run_until(30);
  EXPECT_FALSE(later_ran);
  EXPECT_EQ(q.pending(), 0u);
}

}  // namespace
}  // namespace cohabit::sim
