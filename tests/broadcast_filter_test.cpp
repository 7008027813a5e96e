#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>

#include "engine/broadcast_filter.h"

using namespace medea;

TEST_CASE("a receiver is settled only once recorded, for that genome and list", "[broadcast_filter]") {
  BroadcastFilter filter;
  filter.Configure(20);
  CHECK_FALSE(filter.Settled(1, 100, 2));
  filter.Record(1, 100, 2);
  CHECK(filter.Settled(1, 100, 2));
  CHECK_FALSE(filter.Settled(1, 101, 2));  // the sender carries another genome now
  CHECK_FALSE(filter.Settled(3, 100, 2));  // another sender's records are its own
  CHECK_FALSE(filter.Settled(1, 100, 4));
  filter.ListCleared(2);
  CHECK_FALSE(filter.Settled(1, 100, 2));
  filter.Record(1, 100, 2);
  CHECK(filter.Settled(1, 100, 2));
  filter.Reset();
  CHECK_FALSE(filter.Settled(1, 100, 2));
}

TEST_CASE("a sender's new genome forgets the records of its old one", "[broadcast_filter]") {
  BroadcastFilter filter;
  filter.Configure(20);
  filter.Record(1, 100, 2);
  filter.Record(1, 100, 3);
  filter.Record(1, 101, 4);
  CHECK(filter.Settled(1, 101, 4));
  CHECK_FALSE(filter.Settled(1, 101, 2));
  CHECK_FALSE(filter.Settled(1, 101, 3));
  CHECK_FALSE(filter.Settled(1, 100, 2));
}

TEST_CASE("in a large swarm a sender keeps its first seven receivers, whatever their ids",
          "[broadcast_filter]") {
  BroadcastFilter filter;
  filter.Configure(BroadcastFilter::kWholeSwarm + 100);
  // Seven receivers whose ids are equal modulo the seven slots.
  const RobotId seven[] = {3, 10, 17, 24, 31, 38, 45};
  for (RobotId receiver : seven) filter.Record(0, 7, receiver);
  auto settled = [&] {
    int count = 0;
    for (RobotId receiver : seven) count += filter.Settled(0, 7, receiver);
    return count;
  };
  CHECK(settled() == 7);
  CHECK_FALSE(filter.Settled(0, 7, 52));
  // A cleared list's robot, recorded again, takes its own earlier slot: nobody is evicted.
  filter.ListCleared(10);
  CHECK(settled() == 6);
  filter.Record(0, 7, 10);
  CHECK(settled() == 7);
  // An eighth receiver evicts exactly one of them, and never passes for another.
  filter.Record(0, 7, 52);
  CHECK(filter.Settled(0, 7, 52));
  CHECK(settled() == 6);
  CHECK_FALSE(filter.Settled(0, 7, 59));
  CHECK_FALSE(filter.Settled(0, 8, 52));
}

TEST_CASE("in a small swarm a sender keeps a record of every receiver", "[broadcast_filter]") {
  const std::uint32_t n = BroadcastFilter::kWholeSwarm;
  BroadcastFilter filter;
  filter.Configure(n);
  for (RobotId receiver = 1; receiver < n; ++receiver) filter.Record(0, 9, receiver);
  for (RobotId receiver = 1; receiver < n; ++receiver) CHECK(filter.Settled(0, 9, receiver));
  CHECK_FALSE(filter.Settled(0, 9, 0));
  CHECK_FALSE(filter.Settled(1, 9, 2));  // the next sender's line is its own
  // A bit per receiver after the sender's genome, in one cache line per sender: slots of 8
  // bytes for its n - 1 receivers would take 16 lines.
  CHECK(filter.bytes() <= std::size_t{n} * 64);
}

TEST_CASE("in a small swarm a cleared list forgets its robot's records, and only them",
          "[broadcast_filter]") {
  BroadcastFilter filter;
  filter.Configure(100);
  for (RobotId receiver : {2u, 65u, 99u}) {
    filter.Record(1, 100, receiver);
    filter.Record(70, 200, receiver);
  }
  filter.ListCleared(65);
  CHECK_FALSE(filter.Settled(1, 100, 65));
  CHECK_FALSE(filter.Settled(70, 200, 65));
  CHECK(filter.Settled(1, 100, 2));
  CHECK(filter.Settled(1, 100, 99));
  CHECK(filter.Settled(70, 200, 2));
  CHECK(filter.Settled(70, 200, 99));
  filter.Record(70, 200, 65);
  CHECK(filter.Settled(70, 200, 65));
  CHECK_FALSE(filter.Settled(1, 100, 65));
}

TEST_CASE("an empty slot matches no receiver, whatever genome is asked about", "[broadcast_filter]") {
  for (const std::uint32_t n : {20u, BroadcastFilter::kWholeSwarm + 1}) {
    BroadcastFilter filter;
    filter.Configure(n);
    // A sender without records carries kNoGenome in its line: only the slot can say no.
    CHECK_FALSE(filter.Settled(1, kNoGenome, 2));
    CHECK_FALSE(filter.Settled(1, kNoGenome, 0));
    filter.Record(1, 5, 2);
    filter.ListCleared(2);
    CHECK_FALSE(filter.Settled(1, 5, 2));
    CHECK_FALSE(filter.Settled(1, 5, 3));
  }
}
