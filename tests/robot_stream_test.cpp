// RobotStream (engine/robot_stream.h): a per-robot stream kept as its counter gives the draws of
// a RandomStream kept whole, however its uses split the draws.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "engine/robot_table.h"

using namespace medea;

TEST_CASE("a stream rebuilt for each use draws what one whole stream draws", "[robot_stream]") {
  RobotTable robots;
  robots.Resize(3, 4, 1, 0);
  robots.stream_seed = 77;
  RandomStream whole(77, RandomPurpose::kMutation, 2);
  std::vector<std::uint64_t> expected;
  std::vector<std::uint64_t> drawn;
  // Odd splits, so that a use starts in the middle of a Philox block as well as at its start.
  for (const int draws : {1, 3, 2, 5, 1}) {
    RobotStream use = robots.Stream(RandomPurpose::kMutation, 2);
    for (int i = 0; i < draws; ++i) {
      drawn.push_back((*use).NextBits());
      expected.push_back(whole.NextBits());
    }
  }
  CHECK(drawn == expected);
  CHECK(robots.mutation_draws[2] == whole.counter());
  // The other robots' and purposes' counters did not move.
  CHECK(robots.mutation_draws[1] == 0);
  CHECK(robots.selection_draws[2] == 0);
  CHECK(robots.genome_draws[2] == 0);
  // A Normal uses a variable number of draws; the counter written back follows them.
  RandomStream normal_whole = whole;
  double from_use = 0.0;
  {
    RobotStream use = robots.Stream(RandomPurpose::kMutation, 2);
    from_use = (*use).Normal();
  }
  CHECK(from_use == normal_whole.Normal());
  CHECK(robots.mutation_draws[2] == normal_whole.counter());
}

TEST_CASE("each purpose of the table has its own stream", "[robot_stream]") {
  RobotTable robots;
  robots.Resize(1, 4, 1, 0);
  robots.stream_seed = 5;
  for (const RandomPurpose purpose :
       {RandomPurpose::kInitialGenome, RandomPurpose::kSelection, RandomPurpose::kMutation}) {
    RobotStream use = robots.Stream(purpose, 0);
    CHECK((*use).NextBits() == RandomStream(5, purpose, 0).NextBits());
  }
  CHECK(robots.genome_draws[0] == 1);
  CHECK(robots.selection_draws[0] == 1);
  CHECK(robots.mutation_draws[0] == 1);
}
