// Benchmark of the event log: writes a synthetic stream shaped like a run (~95% receptions, ~5%
// births with 67 weights, a checkpoint every 40,000 events), then reads it back. Prints events/s
// written (Record + Finish, file I/O included), bytes per event, and events/s read.
//
//   build/bench/bench_log [--events N] [--level L] [--path FILE]
//
// Weights are pseudo-random doubles, as mutated genomes are: their mantissas do not compress,
// so the birth share dominates the file size.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/bench_flags.h"
#include "events/log_reader.h"
#include "events/log_writer.h"

using namespace medea;

namespace {

struct SplitMix {
  std::uint64_t state;
  std::uint64_t Next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform() { return double(Next() >> 11) * 0x1.0p-53; }
};

std::vector<Event> MakeEvents(std::int64_t count) {
  constexpr RobotId kRobots = 100;
  SplitMix rng{42};
  std::vector<Event> events;
  events.reserve(static_cast<std::size_t>(count));
  GenomeId next_genome = 0;
  for (std::int64_t i = 0; i < count; ++i) {
    const Time t = StepsToTime(i / 5);  // 100 robots x 0.05 events per robot-step
    const auto robot = static_cast<RobotId>(rng.Next() % kRobots);
    if ((i + 1) % 40000 == 0) {
      events.push_back(CheckpointEvent{t, rng.Next(), kRobots});
    } else if (i % 20 == 0) {
      std::vector<double> weights(67);
      for (double& w : weights) w = 4.0 * rng.Uniform() - 2.0;
      const GenomeId parent = next_genome > 100 ? next_genome - 97 : kNoGenome;
      events.push_back(BirthEvent{t, robot, next_genome, parent,
                                  static_cast<std::uint32_t>(i / 40000),
                                  0.01 + 0.4 * rng.Uniform(), BirthCause::kSelection,
                                  std::move(weights)});
      ++next_genome;
    } else {
      // A recent genome: the population alive is the last ~100 births.
      const GenomeId window = next_genome < 200 ? next_genome : 200;
      const GenomeId g = window > 0 ? next_genome - 1 - rng.Next() % window : 0;
      events.push_back(ReceptionEvent{t, robot, static_cast<RobotId>(rng.Next() % kRobots), g,
                                      0.01 + 0.4 * rng.Uniform()});
    }
  }
  return events;
}

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t count = 5'000'000;
  int level = kDefaultZstdLevel;
  std::string path =
      (std::filesystem::temp_directory_path() / "medea_bench_log.medealog").string();
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--events") == 0) {
      count = static_cast<std::int64_t>(bench::UnsignedFlag(argv[i], argv[i + 1], 1, INT64_MAX));
    } else if (std::strcmp(argv[i], "--level") == 0) {
      level = bench::IntFlag(argv[i], argv[i + 1], 1, 22);
    } else if (std::strcmp(argv[i], "--path") == 0) {
      path = argv[i + 1];
    } else {
      std::fprintf(stderr, "usage: bench_log [--events N] [--level L] [--path FILE]\n");
      return 2;
    }
  }

  const std::vector<Event> events = MakeEvents(count);
  LogHeader header;
  header.engine_version = "bench";
  header.scenario_text = "name = \"bench\"\n";

  LogWriterOptions options;
  options.zstd_level = level;
  const auto t0 = std::chrono::steady_clock::now();
  auto writer = LogWriter::Create(path, header, options);
  if (!writer.ok()) {
    std::fprintf(stderr, "%s\n", writer.error().c_str());
    return 1;
  }
  for (const Event& e : events) (*writer)->Record(e);
  const auto finished = (*writer)->Finish();
  const auto t1 = std::chrono::steady_clock::now();
  if (!finished.ok()) {
    std::fprintf(stderr, "%s\n", finished.error().c_str());
    return 1;
  }
  const auto bytes = std::filesystem::file_size(path);

  auto reader = LogReader::Open(path);
  if (!reader.ok()) {
    std::fprintf(stderr, "%s\n", reader.error().c_str());
    return 1;
  }
  std::int64_t read = 0;
  Event e;
  while ((*reader)->Next(&e)) ++read;
  const auto t2 = std::chrono::steady_clock::now();
  if ((*reader)->status().end != LogEnd::kComplete || read != count) {
    std::fprintf(stderr, "read back %lld events: %s\n", static_cast<long long>(read),
                 (*reader)->status().message.c_str());
    return 1;
  }

  const double write_s = Seconds(t0, t1);
  const double read_s = Seconds(t1, t2);
  std::printf("events            %lld (zstd level %d, %llu frames)\n",
              static_cast<long long>(count), level,
              static_cast<unsigned long long>((*writer)->frames_written()));
  std::printf("write             %.2f M events/s (%.0f ns/event)\n", count / write_s / 1e6,
              write_s / count * 1e9);
  std::printf("size              %llu bytes, %.2f bytes/event\n",
              static_cast<unsigned long long>(bytes), double(bytes) / count);
  std::printf("read              %.2f M events/s (%.0f ns/event)\n", count / read_s / 1e6,
              read_s / count * 1e9);
  std::filesystem::remove(path);
  return 0;
}
