#include "cli/run_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <ostream>

#include "cli/scenario_files.h"
#include "engine/simulation.h"
#include "engine/world.h"
#include "events/event_sink.h"
#include "events/log_writer.h"
#include "replay/indicators.h"
#include "scenario/scenario_text.h"

namespace medea {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// outcome.csv: one row saying whether the swarm survived, for sweeps to collect. Returns the
// same as a sentence for the terminal. Its robots_with_genome_at_end (the robots that would run
// a next generation) is not the last indicators row's active_robots (the robots that lived
// through the last generation carrying a genome): the sentence gives both (README.md,
// "outcome.csv").
Result<std::string> WriteOutcome(const Simulation& sim, std::uint32_t last_generation_active,
                                 const std::string& path) {
  const Time lifetime = sim.world().lifetime_time();
  const Time extinct = sim.extinction_time();
  std::ofstream csv(path, std::ios::binary);
  csv << "outcome,extinction_time,extinction_generation,robots_with_genome_at_end,end_time\n";
  std::string sentence;
  if (extinct < 0) {
    csv << fmt::format("survived,,,{},{}\n", sim.ActiveCount(), sim.now());
    sentence = fmt::format("survived, {} robots carry a genome at the end ({} active in the "
                           "last generation)", sim.ActiveCount(), last_generation_active);
  } else {
    const Time generation = extinct == 0 ? 0 : (extinct - 1) / lifetime;
    csv << fmt::format("extinct,{},{},{},{}\n", extinct, generation, sim.ActiveCount(), sim.now());
    sentence = fmt::format("extinct at step {} (generation {})", extinct / kStep, generation);
  }
  if (!csv) return Error{"cannot write " + path};
  return sentence;
}

}  // namespace

int RunCommand(const RunCommandOptions& options, std::ostream& out, std::ostream& err) {
  // Everything that can be wrong with the input is checked before anything is written.
  std::vector<std::string> overrides = options.overrides;
  if (options.generations) overrides.push_back(fmt::format("run.generations={}", *options.generations));
  Result<ScenarioSpec> spec = LoadScenarioFile(options.scenario_path, overrides);
  if (!spec) {
    err << "medea run: " << spec.error() << "\n";
    return 2;
  }
  Result<World> world = World::Compile(*spec);
  if (!world) {
    err << "medea run: " << options.scenario_path << ": " << world.error() << "\n";
    return 2;
  }
  const ScenarioSpec& s = world->spec();
  const std::string canonical = CanonicalScenarioText(s);
  RunOptions run_options;
  run_options.seed = options.seed;
  run_options.pose_every = options.pose_every;
  // Setting up can still fail (an arena too crowded to place the robots); find out before
  // anything is written, on a throwaway copy.
  if (Result<std::unique_ptr<Simulation>> probe = Simulation::Create(*world, run_options, nullptr);
      !probe) {
    err << "medea run: " << options.scenario_path << ": " << probe.error() << "\n";
    return 2;
  }

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) {
    err << "medea run: cannot create output directory " << options.out_dir << ": " << ec.message()
        << "\n";
    return 2;
  }
  const std::filesystem::path dir(options.out_dir);
  // The log's header is everything a re-run needs: the final spec (after --set and
  // --generations) as canonical text, the seed, and the sampling of poses. It is created first:
  // if it cannot be, nothing else is written.
  const std::string log_path = (dir / "run.mlog").string();
  std::unique_ptr<LogWriter> log;
  if (options.write_log) {
    LogHeader header;
    header.engine_version = kEngineVersion;
    header.scenario_text = canonical;
    header.scenario_hash = ScenarioTextHash(canonical);
    header.seed = options.seed;
    header.pose_every = options.pose_every;
    Result<std::unique_ptr<LogWriter>> writer = LogWriter::Create(log_path, header);
    if (!writer) {
      err << "medea run: " << writer.error() << "\n";
      return 1;
    }
    log = std::move(writer.value());
  } else {
    // A log left by an earlier run in this directory would not describe this one.
    std::filesystem::remove(log_path, ec);
  }
  {
    std::ofstream scenario_out(dir / "scenario.toml", std::ios::binary);
    scenario_out << canonical;
    if (!scenario_out) {
      err << "medea run: cannot write " << (dir / "scenario.toml").string() << "\n";
      return 1;
    }
  }
  const std::string csv_path = (dir / "indicators.csv").string();
  std::ofstream csv(csv_path, std::ios::binary);
  if (!csv) {
    err << "medea run: cannot write " << csv_path << "\n";
    return 1;
  }
  csv << IndicatorCsvHeader() << "\n";

  const Clock::time_point start = Clock::now();
  std::uint32_t rows = 0;
  std::uint32_t last_generation_active = 0;
  // Rows are flushed as they complete, so a run that is stopped leaves every finished generation.
  IndicatorTracker tracker(world->lifetime_time(), CoverageCellCount(world->width(), world->height()),
                          [&](const GenerationRow& row) {
    csv << IndicatorCsvRow(row) << "\n";
    csv.flush();
    ++rows;
    last_generation_active = row.active_robots;
    if (options.progress) err << "\r\033[K";
    if (!options.quiet) {
      fmt::print(out, "gen {:>5}  active {:>4}/{}  list {:>6.2f}  sigma {:.4f}\n", row.generation,
                 row.active_robots, s.robot_count, row.mean_list_size, row.mean_sigma);
      out.flush();
    }
    if (options.progress) {
      const double elapsed = SecondsSince(start);
      const double done = static_cast<double>(row.generation + 1) / s.generations;
      fmt::print(err, "[{}/{} {:3.0f}%] {:.1f} s elapsed, about {:.0f} s left", row.generation + 1,
                 s.generations, 100 * done, elapsed, elapsed / done - elapsed);
      err.flush();
    }
  });


  FanOutSink sinks;
  sinks.Add(&tracker);
  if (log) sinks.Add(log.get());

  Result<std::unique_ptr<Simulation>> sim = Simulation::Create(std::move(world.value()), run_options, &sinks);
  if (!sim) {
    err << "medea run: " << options.scenario_path << ": " << sim.error() << "\n";
    return 2;
  }
  (*sim)->Run();
  tracker.Finish();
  std::uint64_t log_events = 0;
  std::uint64_t log_bytes = 0;
  if (log) {
    Result<Ok> finished = log->Finish();
    if (!finished) {
      err << "medea run: " << finished.error() << "\n";
      return 1;
    }
    log_events = log->events_recorded();
    log_bytes = log->bytes_written();
  }
  if (options.progress) err << "\r\033[K";
  const double seconds = SecondsSince(start);
  const double robot_steps = static_cast<double>((*sim)->now()) / kStep * s.robot_count;
  const Result<std::string> outcome = WriteOutcome(**sim, last_generation_active, (dir / "outcome.csv").string());
  if (!outcome) {
    err << "medea run: " << outcome.error() << "\n";
    return 1;
  }
  fmt::print(out,
             "done: {} generations of {} robots, seed {}: {:.3g} robot-steps in {:.2f} s "
             "({:.3g} robot-steps/s); {} carry a genome at the end\n",
             rows, s.robot_count, options.seed, robot_steps, seconds, robot_steps / seconds,
             (*sim)->ActiveCount());
  fmt::print(out, "outcome: {}\n", *outcome);
  if (log) {
    fmt::print(out, "wrote {}, {}, {} and {} ({} events, {} bytes)\n", csv_path,
               (dir / "scenario.toml").string(), (dir / "outcome.csv").string(), log_path,
               log_events, log_bytes);
  } else {
    fmt::print(out, "wrote {}, {} and {}\n", csv_path, (dir / "scenario.toml").string(),
               (dir / "outcome.csv").string());
  }
  csv.close();
  if (!csv) {
    err << "medea run: error writing " << csv_path << "\n";
    return 1;
  }
  return 0;
}

}  // namespace medea
