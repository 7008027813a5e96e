// Benchmark (issue 16): where a run's memory goes, per robot, on two_suns at constant density
// (the arenas of bench_scale). Prints the heap bytes of every component, counting vector
// capacity: each RobotTable column, the genome lists and the genome store, the coverage sets,
// the speed caches, the event queue; then the heap the allocator reports in use, and the peak
// resident memory above what the process held before the run (its mapped files, its code,
// counted as held before: bench::MakeMappedFilesResident), so that what the components do not
// account for shows as "the rest" and nothing hides.
//
//   build/bench/bench_memory [--robots N] [--generations G] [--seed S]
//
// Lists and coverage sets are fullest late in a generation, so the components are sampled one
// step before each generation end and the sample with the largest sum is printed; each sample
// that is the largest so far also prints a census of the containers (the event queue's buckets
// with storage, the coverage sets by key width, the lists' entries). The grid and
// the neighbour snapshot keep their vectors private: their bytes are the allocator's count for
// a SpeedCaches built on the same world and positions, less the caches this program reads; it is
// built once the peak RSS has been read, so that it does not raise it.
#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "bench/bench_common.h"
#include "bench/bench_flags.h"

using namespace medea;

namespace {

template <typename T>
std::size_t Bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

// Heap bytes in use, as the allocator counts them (small chunks and mmapped ones).
std::size_t HeapInUse() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

struct Part {
  std::string name;
  std::size_t bytes = 0;
};

struct Breakdown {
  std::vector<Part> parts;
  std::size_t total = 0;
  void Add(std::string name, std::size_t bytes) {
    parts.push_back({std::move(name), bytes});
    total += bytes;
  }
};

void AddRobotColumns(const RobotTable& t, Breakdown* b) {
  b->Add("robots.position", Bytes(t.position));
  b->Add("robots.heading", Bytes(t.heading));
  b->Add("robots.heading_cos + heading_sin", Bytes(t.heading_cos) + Bytes(t.heading_sin));
  b->Add("robots.active", Bytes(t.active));
  b->Add("robots.genome", Bytes(t.genome));
  b->Add("robots.sigma", Bytes(t.sigma));
  b->Add("robots.depth", Bytes(t.depth));
  b->Add("robots.weights_slot", Bytes(t.weights_slot));
  b->Add("robots.has_previous", Bytes(t.has_previous));
  b->Add("robots.previous_slot", Bytes(t.previous_slot));
  b->Add("robots.inactive_generations", Bytes(t.inactive_generations));
  b->Add("robots.energy", Bytes(t.energy));
  b->Add("robots.deaf + needs_revival", Bytes(t.deaf) + Bytes(t.needs_revival));
  b->Add("robots.silent_steps", Bytes(t.silent_steps));
  b->Add("robots.active_steps", Bytes(t.active_steps));
  b->Add("robots.harvested + consumed", Bytes(t.harvested) + Bytes(t.consumed));
  b->Add("robots.period", Bytes(t.period));
  b->Add("robots.steps", Bytes(t.steps));
  b->Add("robots.sequence + epoch", Bytes(t.sequence) + Bytes(t.epoch));
  b->Add("robots.outputs", Bytes(t.outputs));
  b->Add("robots.genome_draws + selection_draws + mutation_draws",
         Bytes(t.genome_draws) + Bytes(t.selection_draws) + Bytes(t.mutation_draws));
  std::size_t list_heap = 0;
  for (const GenomeList& list : t.lists) list_heap += list.bytes();
  b->Add("genome lists (objects)", Bytes(t.lists));
  b->Add("genome lists (entries, slots, id hashes)", list_heap);
}

// Every component but the grid and the snapshot, which Finish adds.
Breakdown Measure(const Simulation& sim) {
  const ModelState& state = sim.model_state();
  Breakdown b;
  AddRobotColumns(state.robots, &b);
  b.Add("coverage sets and last cells", state.coverage.bytes());
  const SpeedCaches& caches = sim.speed_caches();
  b.Add("speed caches: proximity readings", caches.proximity_bytes());
  b.Add("speed caches: nearby lists", caches.nearby_bytes());
  b.Add("speed caches: broadcast filter", caches.broadcast_filter().bytes());
  b.Add("event queue", state.queue.bytes());
  b.Add("food, regrowth, (1+1), reality gap",
        Bytes(state.regrow_at) + Bytes(state.one_plus_one.champion_weights) +
            Bytes(state.gap.sun_seen) + Bytes(state.gap.offline_steps));
  return b;
}

// The heap a SpeedCaches of this run holds once built, as the allocator counts it.
std::size_t CachesHeap(const Simulation& sim) {
  const std::size_t before = HeapInUse();
  std::size_t held = 0;
  {
    SpeedCaches caches;
    caches.Configure(sim.world());
    caches.Rebuild(sim.robots().position);
    caches.RefreshSnapshot(sim.robots().position);
    held = HeapInUse() - before;
  }
  return held;
}

// How the containers use their room at the sample: the event queue's buckets, the coverage
// sets by key width, the genome lists.
void PrintCensus(const Simulation& sim) {
  const ModelState& state = sim.model_state();
  const EventQueue::Census q = state.queue.BucketCensus();
  std::printf("event queue: %zu buckets with storage, %zu events in %zu slots (largest %zu)\n",
              q.buckets, q.events, q.slots, q.largest);
  std::size_t sets[9] = {}, cells[9] = {}, slots[9] = {};
  for (RobotId r = 0; r < state.robots.count; ++r) {
    const CellSet& set = state.coverage.cells(r);
    sets[set.width()] += 1;
    cells[set.width()] += set.size();
    slots[set.width()] += set.capacity();
  }
  for (int width : {2, 4, 8}) {
    std::printf("coverage sets of %d-byte keys: %zu, %zu cells in %zu slots\n", width,
                sets[width], cells[width], slots[width]);
  }
  std::size_t entries = 0;
  for (const GenomeList& list : state.robots.lists) entries += list.size();
  std::printf("genome lists: %zu entries\n", entries);
}

struct Options {
  std::uint32_t robots = 10000;
  std::uint32_t generations = 3;
  std::uint64_t seed = 1;
};

Options ParseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const char* value = argv[i + 1];
    if (flag == "--robots") o.robots = bench::U32Flag(flag, value, 1);
    else if (flag == "--generations") o.generations = bench::U32Flag(flag, value, 1);
    else if (flag == "--seed") o.seed = bench::U64Flag(flag, value);
    else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      std::exit(2);
    }
  }
  return o;
}

void Print(const Breakdown& b, double robots) {
  for (const Part& p : b.parts) {
    std::printf("  %-52s %12zu  %8.1f\n", p.name.c_str(), p.bytes,
                static_cast<double>(p.bytes) / robots);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = ParseOptions(argc, argv);
  const ScenarioSpec spec = bench::TwoSunsAtConstantDensity(o.robots, o.generations);
  bench::MakeMappedFilesResident();
  const double rss_before_kb = bench::StatusKb("VmRSS");
  const std::size_t heap_before = HeapInUse();
  Result<World> world = World::Compile(spec);
  if (!world) {
    std::fprintf(stderr, "%s\n", world.error().c_str());
    return 2;
  }
  RunOptions options;
  options.seed = o.seed;
  auto sim = Simulation::Create(std::move(world.value()), options, nullptr);
  if (!sim) {
    std::fprintf(stderr, "%s\n", sim.error().c_str());
    return 2;
  }
  Breakdown peak;
  std::size_t peak_heap = 0;
  std::uint32_t peak_generation = 0;
  for (std::uint32_t g = 1; g <= o.generations; ++g) {
    (*sim)->RunUntil(StepsToTime(std::int64_t{spec.lifetime} * g - 1));
    const std::size_t heap = HeapInUse() - heap_before;
    Breakdown b = Measure(**sim);
    if (b.total > peak.total) {
      PrintCensus(**sim);
      peak = std::move(b);
      peak_heap = heap;
      peak_generation = g;
    }
  }
  (*sim)->Run();
  const double n = o.robots;
  const double hwm_bytes = (bench::StatusKb("VmHWM") - rss_before_kb) * 1024;
  const std::size_t store = (*sim)->robots().genomes->bytes();
  const SpeedCaches& caches = (*sim)->speed_caches();
  peak.Add("speed caches: grid and neighbour snapshot",
           CachesHeap(**sim) - caches.proximity_bytes() - caches.nearby_bytes() -
               caches.broadcast_filter().bytes());
  std::printf("two_suns, %u robots in %.0f x %.0f px, %u generations, seed %llu, digest %016llx\n",
              o.robots, spec.width, spec.height, o.generations,
              static_cast<unsigned long long>(o.seed),
              static_cast<unsigned long long>((*sim)->StateDigest()));
  std::printf("sampled one step before the end of generation %u (the largest sample)\n",
              peak_generation);
  std::printf("  %-52s %12s  %8s\n", "component", "bytes", "per robot");
  Print(peak, n);
  std::printf("  %-52s %12zu  %8.1f\n", "genome store (at the end: its peak)", store,
              static_cast<double>(store) / n);
  const double counted = static_cast<double>(peak.total + store);
  std::printf("  %-52s %12.0f  %8.1f\n", "sum of the components", counted, counted / n);
  std::printf("  %-52s %12zu  %8.1f\n", "heap in use at the sample (allocator)", peak_heap,
              static_cast<double>(peak_heap) / n);
  std::printf("  %-52s %12.0f  %8.1f\n", "peak RSS above the RSS before the run", hwm_bytes,
              hwm_bytes / n);
  std::printf("  %-52s %12.0f  %8.1f\n", "the rest: peak RSS - sum", hwm_bytes - counted,
              (hwm_bytes - counted) / n);
  const double besides_store = hwm_bytes - static_cast<double>(store);
  std::printf("  %-52s %12.0f  %8.1f\n", "peak RSS - genome store", besides_store, besides_store / n);
  return 0;
}
