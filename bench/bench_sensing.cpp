// Benchmark of the proximity-sensing kernel alone, on the dense swarm of a late two_suns run:
// the part of bench_two_suns that grows with local density. Runs two_suns (100 robots, radius
// 32) to --warm steps, freezes the world, then senses every robot --repeat times, with and
// without the fused radio query, and prints nanoseconds per call and a checksum of the readings
// (which must not change when the kernel is optimised).
//
//   build/bench/bench_sensing [--warm STEPS] [--repeat K]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/bench_common.h"
#include "bench/bench_flags.h"
#include "engine/sensors.h"

using namespace medea;

int main(int argc, char** argv) {
  bench::ChooseSensingKernel();
  std::uint64_t warm = 50000;
  int repeat = 2000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--warm") warm = bench::U64Flag(flag, argv[i + 1]);
    else if (flag == "--repeat") repeat = bench::IntFlag(flag, argv[i + 1], 1, 1000000);
    else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  ScenarioSpec spec = bench::LoadShippedScenario("two_suns", {});
  Result<World> world = World::Compile(spec);
  if (!world) return 2;
  RunOptions options;
  auto sim = Simulation::Create(std::move(world.value()), options, nullptr);
  if (!sim) return 2;
  (*sim)->RunUntil(static_cast<Time>(warm) * kStep);
  const World& w = (*sim)->world();
  const RobotTable& robots = (*sim)->robots();
  const double reach = spec.sensor_range + 2 * w.robot_radius();
  NeighbourSnapshot snapshot;
  snapshot.Configure(spec.width, spec.height, reach, robots.count);
  snapshot.Rebuild(robots.position);

  std::vector<RobotId> within;
  double readings[kProximityRays];
  for (int fused = 0; fused < 2; ++fused) {
    double checksum = 0;
    std::size_t heard = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < repeat; ++k) {
      for (RobotId r = 0; r < robots.count; ++r) {
        within.clear();
        SenseProximity(w, robots, snapshot, r, readings, spec.radio_radius,
                       fused ? &within : nullptr);
        if (k == 0) {  // one pass, so the checksum does not depend on --repeat
          for (double v : readings) checksum += v;
          heard += within.size();
        }
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double calls = static_cast<double>(repeat) * robots.count;
    std::printf("%-22s %7.1f ns per call, checksum %.17g, receivers per call %.2f\n",
                fused ? "sensing + radio:" : "sensing:", seconds / calls * 1e9, checksum,
                static_cast<double>(heard) / robots.count);
  }
  return 0;
}
