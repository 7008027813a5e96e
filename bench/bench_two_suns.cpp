// Benchmark (issue 2): two_suns with 100 robots, radio radius 32, for 60,000 steps (150
// generations of 400), on one core, without a sink. Prints robot-steps per second.
//
//   build/bench/bench_two_suns [--scenario NAME] [--robots N] [--radius R] [--steps S] [--seed S]
//                              [--repeat K] [--seeds N]
//
// --scenario runs another shipped scenario of the two suns (two_suns_real: the e-puck swarm,
// issue 14), so that a robot-step of each is measured the same way; --robots and --radius
// override the file's robot count and radio radius when given.
//
// The figure is the best of --repeat runs of seed --seed. How fast a run goes depends on its
// trajectory: a packed swarm costs more per sensor reading than a spread one, and seeds of the same
// scenario differ widely (docs/performance.md, "Benchmarks and seeds"). --seeds N also runs the
// next N - 1 seeds (best of --repeat each) and prints their pooled rate (all robot-steps over all
// seconds), a figure that does not hinge on one trajectory; a change of engine bits moves it far
// less than the seed's.
//
// The scenario is the shipped scenarios/two_suns.toml, so the benchmark measures what users run.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/bench_common.h"
#include "bench/bench_flags.h"

using namespace medea;

int main(int argc, char** argv) {
  bench::ChooseSensingKernel();
  std::string scenario = "two_suns";
  std::vector<std::string> overrides;
  std::uint64_t steps = 60000;
  std::uint64_t seed = 1;
  int repeat = 3;
  int seeds = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const char* value = argv[i + 1];
    if (flag == "--scenario") scenario = value;
    else if (flag == "--robots") overrides.push_back(std::string("robots.count=") + value);
    else if (flag == "--radius") overrides.push_back(std::string("medea.radio_radius=") + value);
    else if (flag == "--steps") steps = bench::U64Flag(flag, value, 1);
    else if (flag == "--seed") seed = bench::U64Flag(flag, value);
    else if (flag == "--repeat") repeat = bench::IntFlag(flag, value, 1, 1000000);
    else if (flag == "--seeds") seeds = bench::IntFlag(flag, value, 1, 1000000);
    else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  ScenarioSpec spec = bench::LoadShippedScenario(scenario, overrides);
  const std::uint32_t robots = spec.robot_count;
  spec.generations = static_cast<std::uint32_t>((steps + spec.lifetime - 1) / spec.lifetime);
  double pooled_steps = 0, pooled_seconds = 0;
  for (int n = 0; n < seeds; ++n) {
    const std::uint64_t run_seed = seed + static_cast<std::uint64_t>(n);
    double best = 0;
    bench::Timed fastest;
    for (int k = 0; k < repeat; ++k) {
      const bench::Timed t = bench::TimeRun(spec, run_seed, nullptr);
      const double rate = t.robot_steps / t.seconds;
      if (rate > best) {
        best = rate;
        fastest = t;
      }
      // The final digest doubles as a determinism check: it must not change with the build.
      std::printf("seed %llu run %d: %.0f robot-steps in %.3f s = %.3g robot-steps/s (%.3g per CPU "
                  "second; final active %u/%u, digest %016llx)\n",
                  static_cast<unsigned long long>(run_seed), k + 1, t.robot_steps, t.seconds, rate,
                  t.robot_steps / t.cpu_seconds, t.final_active, robots,
                  static_cast<unsigned long long>(t.digest));
    }
    pooled_steps += fastest.robot_steps;
    pooled_seconds += fastest.seconds;
    std::printf("best: %.3g robot-steps/s on one core (%s, %u robots, radius %g, %llu steps, "
                "seed %llu)\n",
                best, scenario.c_str(), robots, spec.radio_radius, static_cast<unsigned long long>(steps),
                static_cast<unsigned long long>(run_seed));
  }
  if (seeds > 1) {
    std::printf("pooled over %d seeds from %llu: %.3g robot-steps/s on one core\n", seeds,
                static_cast<unsigned long long>(seed), pooled_steps / pooled_seconds);
  }
  return 0;
}
