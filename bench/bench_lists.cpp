// Benchmark (issue 16): the memory the genome lists take per robot, on two_suns at a given
// size, measured from the lists themselves (the coverage bitmaps and the rest of a run's memory
// are left out, so that the figure is the lists' alone).
//
//   build/bench/bench_lists [--robots N] [--width W] [--height H] [--generations G] [--seed S]
//
// Lists fill up over a generation and empty at its end, so the sizes are sampled one step
// before each generation end and the largest is printed: the lists' own heap (entries, their
// store slots and id hash, counting capacity), the genome store's, and the bytes the same
// entries would take with every entry holding its own copy of the weights (8 + 32 + 8 x weights
// each: an id, the entry, the weights), plus, up to 2,048 robots, a robots x robots matrix of
// genome ids: the layout the store replaced, to compare with (its vectors' spare capacity
// left out, so that figure is a lower bound).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/bench_common.h"
#include "bench/bench_flags.h"

using namespace medea;

namespace {

struct ListSizes {
  std::size_t entries = 0;
  std::size_t list_bytes = 0;   // the lists' heap and the list objects
  std::size_t store_bytes = 0;  // the genome store's heap
  std::size_t live_genomes = 0;
  std::size_t copying_bytes = 0;  // the entries with a copy of the weights each
};

ListSizes Measure(const RobotTable& robots) {
  ListSizes s;
  for (const GenomeList& list : robots.lists) {
    s.entries += list.size();
    s.list_bytes += sizeof(GenomeList) + list.bytes();
  }
  s.store_bytes = robots.genomes->bytes();
  s.live_genomes = robots.genomes->live();
  const std::size_t per_entry =
      sizeof(GenomeId) + sizeof(GenomeCopy) + 8 * std::size_t{robots.weight_count};
  // Each list: three vectors (ids, entries, weights) and two counts.
  const std::size_t list_object = 3 * sizeof(std::vector<double>) + 8;
  s.copying_bytes = s.entries * per_entry + robots.count * list_object;
  if (robots.count <= 2048) {
    s.copying_bytes += std::size_t{robots.count} * robots.count * sizeof(GenomeId);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> overrides;
  std::uint64_t seed = 1;
  std::uint32_t generations = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const std::string value = argv[i + 1];
    if (flag == "--robots") overrides.push_back("robots.count=" + value);
    else if (flag == "--width") overrides.push_back("world.width=" + value);
    else if (flag == "--height") overrides.push_back("world.height=" + value);
    else if (flag == "--generations") generations = bench::U32Flag(flag, value, 1);
    else if (flag == "--seed") seed = bench::U64Flag(flag, value);
    else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  ScenarioSpec spec = bench::LoadShippedScenario("two_suns", overrides);
  spec.generations = generations;
  Result<World> world = World::Compile(spec);
  if (!world) {
    std::fprintf(stderr, "%s\n", world.error().c_str());
    return 2;
  }
  RunOptions options;
  options.seed = seed;
  auto sim = Simulation::Create(std::move(world.value()), options, nullptr);
  if (!sim) {
    std::fprintf(stderr, "%s\n", sim.error().c_str());
    return 2;
  }
  ListSizes peak;
  for (std::uint32_t g = 1; g <= generations; ++g) {
    (*sim)->RunUntil(StepsToTime(std::int64_t{spec.lifetime} * g - 1));
    const ListSizes s = Measure((*sim)->robots());
    if (s.list_bytes + s.store_bytes > peak.list_bytes + peak.store_bytes) peak = s;
  }
  const double n = spec.robot_count;
  std::printf("%u robots, %g x %g, %u weights, %u generations, seed %llu, digest %016llx\n",
              spec.robot_count, spec.width, spec.height, (*sim)->robots().weight_count, generations,
              static_cast<unsigned long long>(seed),
              static_cast<unsigned long long>((*sim)->StateDigest()));
  std::printf("largest lists: %.1f entries per robot, %zu live genomes in the store\n",
              static_cast<double>(peak.entries) / n, peak.live_genomes);
  std::printf("bytes per robot: lists %.0f + store %.0f = %.0f (one copy per entry: %.0f)\n",
              static_cast<double>(peak.list_bytes) / n, static_cast<double>(peak.store_bytes) / n,
              static_cast<double>(peak.list_bytes + peak.store_bytes) / n,
              static_cast<double>(peak.copying_bytes) / n);
  return 0;
}
