// Benchmark (issue 16): two_suns at constant density, from 100 to 100,000 robots. The shipped
// 100-robot arena (1024 x 530) is scaled by sqrt(robots / 100) on each side, so every size has
// the same robots per px^2; each size runs the same generations, without a sink, in a child
// process of its own, so that its peak memory (VmHWM) is its own. Prints per size: the arena,
// robot-steps, microseconds per robot-step (CPU time of the run, and wall time), the peak
// resident memory and the bytes per robot above what the process held before the run (the files
// it maps, its code, counted as held before: bench::MakeMappedFilesResident); of those, the
// genome store's (the weights genome lists share, at its peak) and the others.
// `build/bench/bench_memory` breaks the bytes per robot down by component.
//
// --sparse runs sparse arenas instead, each a square far larger than its swarm needs (4 robots
// in 1e6 x 1e6 px, 100 in 1e5 x 1e5, 1,000 and 10,000 in 1e6 x 1e6), where a cost that follows
// the arena's cells rather than the robots would show.
//
//   build/bench/bench_scale [--sizes 100,1000,10000,100000 | --sparse] [--generations G]
//                           [--seed S] [--min-cpu SECONDS] [--sort-rows-every K] [--rounds R]
//
// --sort-rows-every sets RunOptions::sort_rows_every (0: the rows stay in robot id order), to
// measure what sorting the robots' rows by place gives; it changes no result, so not the digest.
//
// A size whose run takes less than --min-cpu seconds of CPU is run again until the runs add up
// to it, and its fastest run is printed (small sizes are otherwise too short to time); its
// memory is that of its first run, the one a process that runs it once would see.
//
// --rounds runs every size R times, one size after the other in each round, and ends with each
// size's median CPU time per robot-step over the rounds, its ratio to the first size's (the
// scale target is about that ratio), and its fastest and slowest rounds. A shared machine's
// speed drifts by more than the ratio's margin within minutes: sizes measured in alternation see
// the same drift, one after the other they do not.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/bench_common.h"
#include "bench/bench_flags.h"

using namespace medea;

namespace {

// One run's robots and arena (px).
struct Case {
  std::uint32_t robots;
  double width, height;
};

struct Options {
  std::vector<std::uint32_t> sizes = {100, 1000, 10000, 100000};
  bool sparse = false;
  std::uint32_t generations = 3;
  std::uint64_t seed = 1;
  double min_cpu = 1.0;
  std::uint32_t sort_rows_every = RunOptions{}.sort_rows_every;
  std::uint32_t rounds = 1;
};

std::vector<Case> ConstantDensityCases(const std::vector<std::uint32_t>& sizes) {
  std::vector<Case> cases;
  for (std::uint32_t robots : sizes) {
    const Vec2 arena = bench::ConstantDensityArena(robots);
    cases.push_back({robots, arena.x, arena.y});
  }
  return cases;
}

std::vector<Case> SparseCases() {
  return {{4, 1e6, 1e6}, {100, 1e5, 1e5}, {1000, 1e6, 1e6}, {10000, 1e6, 1e6}};
}

// Runs one case and prints its row; called in a child process. Returns the CPU microseconds
// per robot-step of its fastest run.
double RunCase(const Case& c, const Options& o) {
  const std::uint32_t robots = c.robots;
  const ScenarioSpec spec = bench::TwoSunsIn(robots, c.width, c.height, o.generations);
  bench::MakeMappedFilesResident();
  const double rss_before_kb = bench::StatusKb("VmRSS");
  bench::Timed best;
  double cpu_total = 0;
  double hwm_kb = 0;
  int runs = 0;
  do {
    RunOptions options;
    options.sort_rows_every = o.sort_rows_every;
    const bench::Timed t = bench::TimeRun(spec, o.seed, nullptr, options);
    // The memory is the first run's: later runs reuse a heap laid out by the runs before them.
    if (runs == 0) hwm_kb = bench::StatusKb("VmHWM");
    if (runs == 0 || t.cpu_seconds < best.cpu_seconds) best = t;
    cpu_total += t.cpu_seconds;
    ++runs;
  } while (cpu_total < o.min_cpu);
  const double per_robot = (hwm_kb - rss_before_kb) * 1024 / robots;
  const double store_per_robot = static_cast<double>(best.store_bytes) / robots;
  std::printf("%8u  %8.0f x %-8.0f  %12.0f  %9.3f  %9.3f  %8.1f  %8.0f  %8.0f  %8.0f  %4d  "
              "%016llx\n",
              robots, spec.width, spec.height, best.robot_steps,
              1e6 * best.cpu_seconds / best.robot_steps, 1e6 * best.seconds / best.robot_steps,
              hwm_kb / 1024, per_robot, store_per_robot, per_robot - store_per_robot, runs,
              static_cast<unsigned long long>(best.digest));
  return 1e6 * best.cpu_seconds / best.robot_steps;
}

Options ParseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--sparse") {
      o.sparse = true;
      --i;  // a flag without a value
      continue;
    }
    if (i + 1 == argc) {
      std::fprintf(stderr, "bench_scale: %s needs a value\n", flag.c_str());
      std::exit(2);
    }
    const std::string value = argv[i + 1];
    if (flag == "--sizes") o.sizes = bench::UnsignedListFlag(flag, value, 1, 1000000);
    else if (flag == "--generations") o.generations = bench::U32Flag(flag, value, 1);
    else if (flag == "--seed") o.seed = bench::U64Flag(flag, value);
    else if (flag == "--min-cpu") o.min_cpu = bench::DoubleFlag(flag, value, 0);
    else if (flag == "--sort-rows-every") o.sort_rows_every = bench::U32Flag(flag, value);
    else if (flag == "--rounds") o.rounds = bench::U32Flag(flag, value, 1);
    else {
      std::fprintf(stderr, "bench_scale: unknown flag %s\n", flag.c_str());
      std::exit(2);
    }
  }
  return o;
}

// Runs the case in a child process, whose peak memory is then its own; its CPU microseconds per
// robot-step come back through a pipe. Exits if the child fails.
double RunInChild(const Case& c, const Options& o) {
  int fds[2];
  if (pipe(fds) != 0) {
    std::perror("bench_scale: pipe");
    std::exit(1);
  }
  const pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    const double us = RunCase(c, o);
    std::fflush(stdout);
    const bool sent = write(fds[1], &us, sizeof us) == static_cast<ssize_t>(sizeof us);
    _exit(sent ? 0 : 1);
  }
  close(fds[1]);
  double us = 0;
  const bool received =
      child > 0 && read(fds[0], &us, sizeof us) == static_cast<ssize_t>(sizeof us);
  close(fds[0]);
  int status = 0;
  if (!received || waitpid(child, &status, 0) != child || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "bench_scale: the run of %u robots failed\n", c.robots);
    std::exit(1);
  }
  return us;
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

// Each size's median over the rounds and its ratio to the first size's, then the size's fastest
// and slowest round: how far the machine's drift reached while the medians were taken.
void PrintSummary(const std::vector<Case>& cases, const std::vector<std::vector<double>>& us) {
  std::printf("median over %zu round(s), CPU us per robot-step, the ratio to %u robots, and "
              "the fastest and slowest rounds\n",
              us[0].size(), cases[0].robots);
  const double first = Median(us[0]);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const double median = Median(us[i]);
    const auto [fastest, slowest] = std::minmax_element(us[i].begin(), us[i].end());
    std::printf("%8u  %9.3f  %6.2f  %9.3f  %9.3f\n", cases[i].robots, median, median / first,
                *fastest, *slowest);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = ParseOptions(argc, argv);
  bench::ChooseSensingKernel();
  std::printf("two_suns %s: %u generations, seed %llu, rows sorted every %u steps from %u "
              "robots, no sink, one core\n",
              o.sparse ? "in sparse arenas" : "at constant density", o.generations,
              static_cast<unsigned long long>(o.seed), o.sort_rows_every,
              RunOptions{}.sort_rows_from);
  std::printf("  robots  arena (px)           robot-steps  us/step    us/step    max RSS   "
              "bytes/    of which  others    runs  final digest\n");
  std::printf("                                             (CPU)      (wall)     (MB)      "
              "robot     store\n");
  std::fflush(stdout);
  const std::vector<Case> cases = o.sparse ? SparseCases() : ConstantDensityCases(o.sizes);
  std::vector<std::vector<double>> us(cases.size());
  for (std::uint32_t round = 0; round < o.rounds; ++round) {
    for (std::size_t i = 0; i < cases.size(); ++i) us[i].push_back(RunInChild(cases[i], o));
  }
  PrintSummary(cases, us);
  return 0;
}
