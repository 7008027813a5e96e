#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "engine/event_queue.h"

using namespace medea;

namespace {

std::vector<ScheduledEvent> MakeEvents(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::vector<ScheduledEvent> events;
  for (int i = 0; i < count; ++i) {
    ScheduledEvent e;
    // Mostly near times, with some far beyond the calendar window and sub-step offsets.
    const bool far = rng() % 10 == 0;
    e.time = far ? static_cast<Time>(rng() % 50'000'000) : static_cast<Time>(rng() % 20'000);
    e.rank = static_cast<EventRank>(rng() % 6);
    e.entity = static_cast<std::uint32_t>(rng() % 50);
    e.sequence = static_cast<std::uint32_t>(i);  // unique keys
    events.push_back(e);
  }
  return events;
}

std::vector<ScheduledEvent> Drain(EventQueue& queue) {
  std::vector<ScheduledEvent> out;
  while (!queue.Empty()) out.push_back(queue.Pop());
  return out;
}

bool SameKey(const ScheduledEvent& a, const ScheduledEvent& b) {
  return !EventBefore(a, b) && !EventBefore(b, a);
}

}  // namespace

TEST_CASE("the queue pops in key order whatever the insertion order", "[queue]") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    std::vector<ScheduledEvent> events = MakeEvents(seed, 3000);
    std::vector<ScheduledEvent> expected = events;
    std::sort(expected.begin(), expected.end(), EventBefore);

    std::mt19937_64 shuffler(seed * 7919);
    for (int round = 0; round < 3; ++round) {
      std::shuffle(events.begin(), events.end(), shuffler);
      EventQueue queue;
      for (const ScheduledEvent& e : events) queue.Push(e);
      REQUIRE(queue.size() == events.size());
      const std::vector<ScheduledEvent> popped = Drain(queue);
      REQUIRE(popped.size() == expected.size());
      for (std::size_t i = 0; i < popped.size(); ++i) REQUIRE(SameKey(popped[i], expected[i]));
    }
  }
}

TEST_CASE("events pushed while draining keep the total order", "[queue]") {
  // Simulates the engine: popping an event schedules follow-ups at the same time with a later
  // rank and at later times.
  EventQueue queue;
  std::vector<ScheduledEvent> popped;
  std::uint32_t seq = 0;
  for (std::uint32_t robot = 0; robot < 20; ++robot) {
    queue.Push({0, EventRank::kRobotStep, robot, seq++, 0});
  }
  while (!queue.Empty() && popped.size() < 20000) {
    const ScheduledEvent e = queue.Pop();
    if (!popped.empty()) REQUIRE(EventBefore(popped.back(), e));
    popped.push_back(e);
    if (e.rank == EventRank::kRobotStep) {
      queue.Push({e.time, EventRank::kBroadcast, e.entity, seq++, 0});
      queue.Push({e.time + 1000 + (e.entity % 3) * 7, EventRank::kRobotStep, e.entity, seq++, 0});
      if (e.entity == 3) queue.Push({e.time + 5'000'000, EventRank::kGenerationEnd, 3, seq++, 0});
    }
  }
  REQUIRE(popped.size() == 20000);
}

TEST_CASE("a batch holds every event of one time and rank, in key order", "[queue]") {
  EventQueue queue;
  queue.Push({1000, EventRank::kRobotStep, 5, 0, 0});
  queue.Push({1000, EventRank::kBroadcast, 1, 0, 0});
  queue.Push({1000, EventRank::kRobotStep, 2, 0, 0});
  queue.Push({2000, EventRank::kRobotStep, 1, 0, 0});
  queue.Push({1000, EventRank::kGenerationEnd, 9, 0, 0});
  std::vector<ScheduledEvent> batch;
  queue.PopBatch(&batch);
  REQUIRE(batch.size() == 1);
  CHECK(batch[0].rank == EventRank::kGenerationEnd);
  queue.PopBatch(&batch);
  REQUIRE(batch.size() == 2);
  CHECK(batch[0].entity == 2);
  CHECK(batch[1].entity == 5);
  // The batch's handler may still push at the batch's time with a later rank.
  queue.Push({1000, EventRank::kBroadcast, 0, 0, 0});
  queue.PopBatch(&batch);
  REQUIRE(batch.size() == 2);
  CHECK(batch[0].entity == 0);
  CHECK(batch[1].entity == 1);
  queue.PopBatch(&batch);
  REQUIRE(batch.size() == 1);
  CHECK(batch[0].time == 2000);
  CHECK(queue.Empty());
}

TEST_CASE("far future events come back after the calendar window", "[queue]") {
  EventQueue queue;
  queue.Push({400'000'000, EventRank::kCheckpoint, 0, 0, 0});
  queue.Push({3'000, EventRank::kRobotStep, 0, 0, 0});
  queue.Push({2'000'000, EventRank::kRobotStep, 0, 1, 0});
  CHECK(queue.Pop().time == 3'000);
  CHECK(queue.Pop().time == 2'000'000);
  CHECK(queue.Pop().time == 400'000'000);
  CHECK(queue.Empty());
}

TEST_CASE("the queue's storage stays that of a few steps over many generations", "[queue]") {
  // Synchronous robots: every step n steps and n broadcasts, every 400 steps n generation ends
  // (scheduled a lifetime ahead, into buckets that then sit idle until the ring comes round).
  const std::uint32_t n = 1000;
  const Time lifetime = StepsToTime(400);
  EventQueue q;
  for (std::uint32_t r = 0; r < n; ++r) {
    q.Push({0, EventRank::kRobotStep, r, 0, 0});
    q.Push({lifetime, EventRank::kGenerationEnd, r, 0, 0});
  }
  std::vector<ScheduledEvent> batch;
  std::size_t most = 0;
  while (q.Top().time < 10 * lifetime) {
    q.PopBatch(&batch);
    const Time t = batch.front().time;
    for (const ScheduledEvent& e : batch) {
      if (e.rank == EventRank::kRobotStep) {
        q.Push({t + kStep, EventRank::kRobotStep, e.entity, 0, 0});
        q.Push({t, EventRank::kBroadcast, e.entity, 0, 0});
      } else if (e.rank == EventRank::kGenerationEnd) {
        q.Push({t + lifetime, EventRank::kGenerationEnd, e.entity, 0, 0});
      }
    }
    most = std::max(most, q.bytes());
  }
  // The ring's vectors, and five buckets' storage of at most 3 n events each (a step's steps and
  // broadcasts, with a generation's ends) rounded up to a power of two, whatever the number of
  // generations: without freeing what buckets leave idle, each generation end left one more such
  // storage behind (1,056,768 bytes here, 2,039,808 after 20 generations).
  const std::size_t ring = 1024 * sizeof(std::vector<ScheduledEvent>);
  INFO("most bytes " << most);
  CHECK(most <= ring + 5 * 4096 * sizeof(ScheduledEvent));
}
