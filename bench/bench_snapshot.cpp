// Benchmark of snapshots (docs/performance.md, "Snapshots"): for two_suns and commons at their
// shipped sizes, the size of one snapshot, the time to save one (encode) and to restore one
// (decode, checks, caches), the share of the log's bytes the default run.snapshot_every takes,
// and the time `--resume` takes against the stretch since the snapshot it resumes from.
//
//   build/bench/bench_snapshot [--generations G]
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench/bench_common.h"
#include "bench/bench_flags.h"
#include "runs/run_to_directory.h"

using namespace medea;

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void SaveAndRestore(const ScenarioSpec& spec, std::uint32_t at_generation) {
  Result<World> world = World::Compile(spec);
  RunOptions options;
  options.seed = 1;
  auto sim = Simulation::Create(world.value(), options, nullptr);
  (*sim)->RunThroughCheckpoint(StepsToTime(std::int64_t{at_generation} * spec.lifetime));
  constexpr int kRepeat = 20;
  Clock::time_point start = Clock::now();
  std::vector<std::uint8_t> state;
  for (int i = 0; i < kRepeat; ++i) state = (*sim)->SaveState();
  const double save = Since(start) / kRepeat;
  start = Clock::now();
  for (int i = 0; i < kRepeat; ++i) {
    auto restored = Simulation::Restore(world.value(), options, nullptr, state);
    if (!restored.ok()) std::exit(1);
  }
  const double restore = Since(start) / kRepeat;
  std::printf("  snapshot at generation %u: %zu bytes before compression; save %.2f ms, "
              "restore %.2f ms\n", at_generation, state.size(), 1e3 * save, 1e3 * restore);
}

std::uint64_t LogBytes(const ScenarioSpec& spec, const std::string& dir) {
  RunDirectoryOptions options;
  options.out_dir = dir;
  const RunResult result = RunToDirectory(spec, 1, options);
  if (!result.ok()) std::exit(1);
  return result.summary().log_bytes;
}

// Stops the run right after generation `stop_after` (as SIGTERM would), then times --resume.
void Resume(const ScenarioSpec& spec, const std::string& dir, std::uint32_t stop_after,
            double whole_seconds) {
  static volatile std::sig_atomic_t stop = 0;
  stop = 0;
  RunDirectoryOptions options;
  options.out_dir = dir;
  options.stop_signal = &stop;
  options.on_generation = [&](const RunProgress& p) {
    if (p.row.generation + 1 == stop_after) stop = SIGTERM;
  };
  (void)RunToDirectory(spec, 1, options);
  RunDirectoryOptions resume;
  resume.out_dir = dir;
  const Clock::time_point start = Clock::now();
  const RunResult result = ResumeInDirectory(resume, nullptr);
  const double seconds = Since(start);
  if (!result.ok()) std::exit(1);
  // The snapshot it resumed from is the stop's own, at generation stop_after.
  const double stretch = whole_seconds * (spec.generations - stop_after) / spec.generations;
  std::printf("  resume after generation %u of %u: %.2f s; the rest of the run alone takes "
              "about %.2f s (%.2f s over)\n", stop_after, spec.generations, seconds, stretch,
              seconds - stretch);
}

void Measure(const char* name, ScenarioSpec spec) {
  std::printf("%s: %u robots, %u generations, run.snapshot_every %u\n", name, spec.robot_count,
              spec.generations, spec.snapshot_every);
  SaveAndRestore(spec, spec.generations / 2);
  const std::string dir = "/tmp/medea_bench_snapshot";
  const Clock::time_point start = Clock::now();
  const std::uint64_t with = LogBytes(spec, dir + "/with");
  const double whole = Since(start);
  ScenarioSpec without_spec = spec;
  without_spec.snapshot_every = 0;
  const std::uint64_t without = LogBytes(without_spec, dir + "/without");
  std::printf("  log: %llu bytes with snapshots, %llu without: %.2f%% of the log (run %.2f s)\n",
              static_cast<unsigned long long>(with), static_cast<unsigned long long>(without),
              100.0 * static_cast<double>(with - without) / static_cast<double>(with), whole);
  Resume(spec, dir + "/resume", spec.generations * 2 / 3, whole);
  std::filesystem::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  bench::ChooseSensingKernel();
  std::uint32_t generations = 150;
  if (argc == 3 && std::string(argv[1]) == "--generations") {
    generations = bench::U32Flag(argv[1], argv[2], 1);
  }
  const std::string g = "run.generations=" + std::to_string(generations);
  Measure("two_suns", bench::LoadShippedScenario("two_suns", {g}));
  Measure("commons", bench::LoadShippedScenario("commons", {g}));
  return 0;
}
