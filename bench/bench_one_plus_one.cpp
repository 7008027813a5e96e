// Benchmark (issue 14): a robot-step of (1+1)-RESTART-ONLINE against one of two_suns (mEDEA), on
// one core, without a sink. Each runs its shipped scenario: one_plus_one_restart with --robots
// (10) for --steps (150,000, its 1000 evaluations), two_suns as shipped (100 robots, 60,000
// steps: bench_two_suns's run). Prints robot-steps per second of each, per wall second and per
// CPU second (best of --repeat), and the ratio of their costs per CPU second, which waiting for a
// core on a shared machine does not change.
//
//   build/bench/bench_one_plus_one [--robots N] [--steps S] [--seed S] [--repeat K]
//
// The (1+1) robot runs an 18-weight perceptron in the obstacles map, with no radio, and adds the
// fitness term each step; the two_suns robot a 67-weight network with a radio in an empty arena.
// (two_suns with only 10 robots is no yardstick: most of them soon stand inactive, which costs
// almost nothing.)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/bench_common.h"
#include "bench/bench_flags.h"

using namespace medea;

namespace {

struct Rates {
  double wall = 0;
  double cpu = 0;
};

Rates Best(const char* label, ScenarioSpec spec, std::uint64_t steps, std::uint64_t seed,
           int repeat) {
  spec.generations = static_cast<std::uint32_t>((steps + spec.lifetime - 1) / spec.lifetime);
  Rates best;
  for (int k = 0; k < repeat; ++k) {
    const bench::Timed t = bench::TimeRun(spec, seed, nullptr);
    const double rate = t.robot_steps / t.seconds;
    best.wall = std::max(best.wall, rate);
    best.cpu = std::max(best.cpu, t.robot_steps / t.cpu_seconds);
    std::printf("%s run %d: %.0f robot-steps in %.3f s = %.3g robot-steps/s (%.3g per CPU second; "
                "digest %016llx)\n",
                label, k + 1, t.robot_steps, t.seconds, rate, t.robot_steps / t.cpu_seconds,
                static_cast<unsigned long long>(t.digest));
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint32_t robots = 10;
  std::uint64_t steps = 150000;
  std::uint64_t seed = 1;
  int repeat = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const char* value = argv[i + 1];
    if (flag == "--robots") robots = bench::U32Flag(flag, value, 1);
    else if (flag == "--steps") steps = bench::U64Flag(flag, value, 1);
    else if (flag == "--seed") seed = bench::U64Flag(flag, value);
    else if (flag == "--repeat") repeat = bench::IntFlag(flag, value, 1, 1000000);
    else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  const std::string count = "robots.count=" + std::to_string(robots);
  const Rates one_plus_one =
      Best("one_plus_one_restart", bench::LoadShippedScenario("one_plus_one_restart", {count}),
           steps, seed, repeat);
  const Rates two_suns = Best("two_suns", bench::LoadShippedScenario("two_suns", {}), 60000, seed,
                              repeat);
  std::printf("best: one_plus_one_restart (%u robots, %llu steps) %.3g robot-steps/s (%.3g per CPU "
              "second), two_suns (100 robots, 60000 steps) %.3g (%.3g per CPU second), seed %llu: "
              "a (1+1) robot-step costs %.2f of a two_suns one in CPU time\n",
              robots, static_cast<unsigned long long>(steps), one_plus_one.wall, one_plus_one.cpu,
              two_suns.wall, two_suns.cpu, static_cast<unsigned long long>(seed),
              two_suns.cpu / one_plus_one.cpu);
  return 0;
}
