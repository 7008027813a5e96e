// Benchmark (issue 4): free_run_then_energy in its energy phase (the switch moved to
// generation 0 and run for 75 generations, the length of the scenario's energy phase: 100
// robots, 2000 food items, obstacles, 64 px sensors), with the event log
// written to a temporary file as `medea run` does. Prints robot-steps per second on one core,
// and the same run without the log for the logging overhead.
//
//   build/bench/bench_energy [--generations G] [--seed S] [--repeat K] [--log PATH]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/bench_common.h"
#include "bench/bench_flags.h"
#include "events/log_writer.h"
#include "scenario/scenario_text.h"

using namespace medea;

int main(int argc, char** argv) {
  bench::ChooseSensingKernel();
  std::uint32_t generations = 75;  // the length of the energy phase of the scenario
  std::uint64_t seed = 1;
  int repeat = 3;
  std::string log_path = "/tmp/medea_bench_energy.mlog";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const char* value = argv[i + 1];
    if (flag == "--generations") generations = bench::U32Flag(flag, value, 1);
    else if (flag == "--seed") seed = bench::U64Flag(flag, value);
    else if (flag == "--repeat") repeat = bench::IntFlag(flag, value, 1, 1000000);
    else if (flag == "--log") log_path = value;
    else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  const ScenarioSpec spec = bench::LoadShippedScenario(
      "free_run_then_energy",
      {"energy.from_generation=0", "run.generations=" + std::to_string(generations)});
  LogHeader header;
  header.engine_version = kEngineVersion;
  header.scenario_text = CanonicalScenarioText(spec);
  header.scenario_hash = ScenarioTextHash(header.scenario_text);
  header.seed = seed;

  double best_logged = 0, best_plain = 0;
  for (int k = 0; k < repeat; ++k) {
    Result<std::unique_ptr<LogWriter>> writer = LogWriter::Create(log_path, header);
    if (!writer) {
      std::fprintf(stderr, "%s\n", writer.error().c_str());
      return 2;
    }
    const bench::Timed logged = bench::TimeRun(spec, seed, writer->get());
    if (Result<Ok> done = (*writer)->Finish(); !done) {
      std::fprintf(stderr, "%s\n", done.error().c_str());
      return 1;
    }
    const bench::Timed plain = bench::TimeRun(spec, seed, nullptr);
    const double rate_logged = logged.robot_steps / logged.seconds;
    const double rate_plain = plain.robot_steps / plain.seconds;
    best_logged = std::max(best_logged, rate_logged);
    best_plain = std::max(best_plain, rate_plain);
    std::printf("run %d: logged %.3g robot-steps/s (%.3f s, %llu events, %llu bytes), "
                "unlogged %.3g robot-steps/s (%.3f s); final active %u\n",
                k + 1, rate_logged, logged.seconds,
                static_cast<unsigned long long>((*writer)->events_recorded()),
                static_cast<unsigned long long>((*writer)->bytes_written()), rate_plain,
                plain.seconds, logged.final_active);
  }
  std::printf("best: %.3g robot-steps/s on one core with the log, %.3g without "
              "(free_run_then_energy energy phase, 100 robots, 2000 items, %u generations)\n",
              best_logged, best_plain, generations);
  return 0;
}
