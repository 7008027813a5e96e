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
  // The ring's vectors, and three buckets' storage of 16-byte events, rounded up to powers of
  // two: room for n events for two steps, and for 2 n in the bucket of a generation end (its
  // ends and the steps due then), whatever the number of generations. Without freeing what
  // buckets leave idle, each generation end left one more storage behind (2,039,808 bytes after
  // 20 generations with 24-byte events); without the reuse of a drained step's storage for its
  // broadcasts, a bucket needed room for 2 n events every step, and 3 n at a generation end.
  // The ring: a 2-byte storage index per step of the window. Beside it, the vector of the
  // buckets' storage, grown to four headers (a generation end's bucket holds storage beside the
  // steps' two), and the list of spare indices, grown to one.
  const std::size_t ring = 512 * 2;
  const std::size_t headers = 4 * sizeof(std::vector<int>) + 2;
  INFO("most bytes " << most);
  CHECK(most == ring + headers + (2048 + 2 * 1024) * 16);
}

TEST_CASE("a step's broadcasts reuse the storage its moves leave", "[queue]") {
  EventQueue q;
  for (std::uint32_t r = 0; r < 100; ++r) q.Push({5 * kStep, EventRank::kRobotStep, r, 0, 0});
  CHECK(q.BucketCensus().slots == 128);  // 100 events of 16 bytes, doubled up to 128
  const std::size_t with_moves = q.bytes();
  std::vector<ScheduledEvent> batch;
  q.PopBatch(&batch);
  REQUIRE(batch.size() == 100);
  for (std::uint32_t r = 100; r-- > 0;) q.Push({5 * kStep, EventRank::kBroadcast, r, 0, 0});
  CHECK(q.bytes() == with_moves);  // the same storage, pushed in reverse and sorted on insert
  q.PopBatch(&batch);
  REQUIRE(batch.size() == 100);
  for (std::uint32_t r = 0; r < 100; ++r) CHECK(batch[r].entity == r);
  const EventQueue::Census census = q.BucketCensus();
  CHECK(census.buckets == 1);
  CHECK(census.events == 0);
  CHECK(census.slots == 128);
}

TEST_CASE("events come back with every field, at every offset in a step and round the ring",
          "[queue]") {
  // Extreme entities, sequences and tokens, offsets 0 and kStep - 1 within a step, over a window
  // that the ring wraps round several times; against a sort of the same events.
  std::vector<ScheduledEvent> events;
  for (std::uint32_t i = 0; i < 4000; ++i) {
    const Time step = static_cast<Time>(i % 5) * 997 + static_cast<Time>(i / 5);
    const Time offset = i % 3 == 0 ? 0 : (i % 3 == 1 ? kStep - 1 : i % kStep);
    const auto entity = i % 7 == 0 ? ~std::uint32_t{0} - i % 2 : i % 11;
    const auto sequence = i % 13 == 0 ? ~std::uint32_t{0} - i : i;
    events.push_back({step * kStep + offset, static_cast<EventRank>(i % 6), entity, sequence,
                      ~std::uint32_t{0} - 3 * i});
  }
  std::vector<ScheduledEvent> expected = events;
  std::sort(expected.begin(), expected.end(), EventBefore);
  EventQueue q;
  std::mt19937_64 rng(3);
  std::shuffle(events.begin(), events.end(), rng);
  for (const ScheduledEvent& e : events) q.Push(e);  // beyond the window: the overflow heap
  std::vector<ScheduledEvent> popped;
  while (!q.Empty()) {
    if (popped.size() == 2500) {
      // Mid-run, the pending events as a snapshot sees them (unpacked from any ring position).
      const std::vector<ScheduledEvent> pending = q.Pending();
      REQUIRE(pending.size() == expected.size() - popped.size());
      CHECK(pending.front().time == expected[popped.size()].time);
      CHECK(pending.back().token == expected.back().token);
    }
    popped.push_back(q.Pop());
  }
  REQUIRE(popped.size() == expected.size());
  for (std::size_t i = 0; i < popped.size(); ++i) {
    REQUIRE(popped[i].time == expected[i].time);
    REQUIRE(popped[i].rank == expected[i].rank);
    REQUIRE(popped[i].entity == expected[i].entity);
    REQUIRE(popped[i].sequence == expected[i].sequence);
    REQUIRE(popped[i].token == expected[i].token);
  }
}
