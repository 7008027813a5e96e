// Shared pieces of the benchmark programs: load a shipped scenario, time one run.
#pragma once

#include <sys/mman.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/sensors.h"
#include "engine/simulation.h"
#include "scenario/scenario_parse.h"

namespace medea::bench {

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Loads scenarios/NAME.toml from the source tree (maps resolved there); exits on error.
inline ScenarioSpec LoadShippedScenario(const std::string& name,
                                        const std::vector<std::string>& overrides) {
  const std::string dir = std::string(MEDEA_SOURCE_DIR) + "/scenarios/";
  const std::string text = ReadFile(dir + name + ".toml");
  ScenarioSource source{text, name, overrides,
                        [dir](const std::string& path) -> Result<std::string> {
                          return ReadFile(dir + path);
                        }};
  Result<ScenarioSpec> spec = ParseScenario(source);
  if (!spec) {
    std::fprintf(stderr, "%s\n", spec.error().c_str());
    std::exit(2);
  }
  return spec.value();
}

// The sensing kernel the runs use: the default (the widest this machine runs) or the one
// MEDEA_SENSING_KERNEL names (4, avx2, avx512), as `medea` does; printed, since a figure means
// little without it. Exits on a kernel this machine cannot run.
inline void ChooseSensingKernel() {
  if (const char* key = std::getenv("MEDEA_SENSING_KERNEL"); key != nullptr && *key != '\0') {
    Result<SensingKernel> forced = ForceSensingKernel(key);
    if (!forced) {
      std::fprintf(stderr, "MEDEA_SENSING_KERNEL: %s\n", forced.error().c_str());
      std::exit(2);
    }
  }
  const SensingKernel kernel = ActiveSensingKernel();
  std::printf("sensing kernel: %s (MEDEA_SENSING_KERNEL=%s)\n", SensingKernelName(kernel),
              SensingKernelKey(kernel));
}

// CPU time of the calling thread. On a shared machine a run can wait for a core; wall time counts
// the wait, this does not (both are printed: the wall-time figure is the one quoted).
inline double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timed {
  double seconds = 0;
  double cpu_seconds = 0;
  double robot_steps = 0;
  std::uint32_t final_active = 0;
  std::uint64_t digest = 0;
  // The genome store's heap at the end of the run: its peak, since its vectors never shrink.
  std::size_t store_bytes = 0;
};

// The shipped two_suns arena (100 robots in 1024 x 530 px) scaled by sqrt(robots / 100) on
// each side: the arena of that many robots at the shipped density.
inline Vec2 ConstantDensityArena(std::uint32_t robots) {
  const double scale = std::sqrt(robots / 100.0);
  const ScenarioSpec base = LoadShippedScenario("two_suns", {});
  return {base.width * scale, base.height * scale};
}

// two_suns with robots in a width x height arena for generations, the suns kept 50 px in from
// the east and west walls at mid-height.
inline ScenarioSpec TwoSunsIn(std::uint32_t robots, double width, double height,
                              std::uint32_t generations) {
  ScenarioSpec spec = LoadShippedScenario(
      "two_suns", {"robots.count=" + std::to_string(robots),
                   "world.width=" + std::to_string(width),
                   "world.height=" + std::to_string(height),
                   "run.generations=" + std::to_string(generations)});
  spec.sun_positions = {{spec.width - 50.0, spec.height / 2}, {50.0, spec.height / 2}};
  return spec;
}

inline ScenarioSpec TwoSunsAtConstantDensity(std::uint32_t robots, std::uint32_t generations) {
  const Vec2 arena = ConstantDensityArena(robots);
  return TwoSunsIn(robots, arena.x, arena.y, generations);
}

// A field of /proc/self/status in kB ("VmHWM", "VmRSS"), or 0.
inline double StatusKb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(field + ":", 0) == 0) {
      return std::strtod(line.c_str() + field.size() + 1, nullptr);
    }
  }
  return 0;
}

// Maps every page of the files the process maps (its code, its libraries' code and read-only
// data) into its page tables, so that the RSS read before a run already counts them. A forked
// child does not inherit its parent's mappings of file pages: without this, the child's run would
// fault in code its parent held resident and count it as the run's memory, though it is shared
// with every process that runs it and the same for 100 robots as for 100,000. The same goes for
// code that no earlier work in the process ran.
inline void MakeMappedFilesResident() {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    std::istringstream fields(line);
    std::string range, perms, offset, device, inode, path;
    fields >> range >> perms >> offset >> device >> inode >> path;
    if (path.empty() || path[0] != '/' || perms[0] != 'r') continue;
    const std::size_t dash = range.find('-');
    const std::uintptr_t begin = std::stoull(range.substr(0, dash), nullptr, 16);
    const std::uintptr_t end = std::stoull(range.substr(dash + 1), nullptr, 16);
    // Errors other than an old kernel's are pages past a file's end: nothing to map there.
    if (madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_READ) != 0 &&
        errno == EINVAL) {
      std::fprintf(stderr, "madvise(MADV_POPULATE_READ) unsupported: RSS figures count code\n");
      return;
    }
  }
}

// Runs spec with seed (and the other options given) to its end, into sink (may be null), and
// times it.
inline Timed TimeRun(const ScenarioSpec& spec, std::uint64_t seed, EventSink* sink,
                     RunOptions options = {}) {
  Result<World> world = World::Compile(spec);
  if (!world) {
    std::fprintf(stderr, "%s\n", world.error().c_str());
    std::exit(2);
  }
  options.seed = seed;
  auto sim = Simulation::Create(std::move(world.value()), options, sink);
  if (!sim) {
    std::fprintf(stderr, "%s\n", sim.error().c_str());
    std::exit(2);
  }
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuSeconds();
  (*sim)->Run();
  Timed t;
  t.cpu_seconds = ThreadCpuSeconds() - cpu_start;
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.robot_steps = static_cast<double>((*sim)->now()) / kStep * spec.robot_count;
  t.final_active = (*sim)->ActiveCount();
  t.digest = (*sim)->StateDigest();
  t.store_bytes = (*sim)->robots().genomes->bytes();
  return t;
}

}  // namespace medea::bench
