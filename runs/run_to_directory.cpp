#include "runs/run_to_directory.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "engine/coverage_map.h"
#include "engine/simulation.h"
#include "engine/world.h"
#include "events/event_sink.h"
#include "events/log_writer.h"
#include "runs/run_directory.h"
#include "scenario/scenario_text.h"

namespace medea {
namespace {

using Clock = std::chrono::steady_clock;

// Holds the events a simulation emits while it is created (the initial births) until the
// output files exist, then passes them and every later event on. So creating the simulation is
// the one check of the scenario, and it comes before anything is written.
class HeldSink final : public EventSink {
 public:
  void Record(const Event& event) override {
    if (target_ != nullptr) {
      target_->Record(event);
    } else {
      held_.push_back(event);
    }
  }
  void Release(EventSink* target) {
    target_ = target;
    for (const Event& event : held_) target_->Record(event);
    held_.clear();
  }

 private:
  EventSink* target_ = nullptr;
  std::vector<Event> held_;
};

RunError BadInput(std::string message) { return RunError{RunFailure::kBadInput, std::move(message)}; }
RunError WriteFailed(std::string message) {
  return RunError{RunFailure::kWriteFailed, std::move(message)};
}

std::string ScenarioError(const RunDirectoryOptions& options, const std::string& error) {
  return options.scenario_name.empty() ? error : options.scenario_name + ": " + error;
}

// The files a run writes as it goes: the log (if any), scenario.toml, indicators.csv.
struct OpenOutputs {
  std::unique_ptr<LogWriter> log;
  std::ofstream indicators;
};

Result<OpenOutputs> OpenRunFiles(const Simulation& sim, std::uint64_t seed,
                                 const RunDirectoryOptions& options, const RunSummary& paths) {
  OpenOutputs outputs;
  // An outcome.csv left by an earlier run here would make this one look complete if it failed.
  std::error_code removed;
  std::filesystem::remove(paths.outcome_path, removed);
  const std::string canonical = CanonicalScenarioText(sim.world().spec());
  // The log is created first: if it cannot be, nothing else is written.
  if (options.write_log) {
    LogHeader header;
    header.engine_version = kEngineVersion;
    header.scenario_text = canonical;
    header.scenario_hash = ScenarioTextHash(canonical);
    header.seed = seed;
    header.pose_every = options.pose_every;
    Result<std::unique_ptr<LogWriter>> writer = LogWriter::Create(paths.log_path, header);
    if (!writer) return Error{writer.error()};
    outputs.log = std::move(writer.value());
  } else {
    // A log left by an earlier run in this directory would not describe this one.
    std::error_code ec;
    std::filesystem::remove(std::filesystem::path(options.out_dir) / kRunLogName, ec);
  }
  std::ofstream scenario(paths.scenario_path, std::ios::binary);
  scenario << canonical;
  if (!scenario) return Error{"cannot write " + paths.scenario_path};
  outputs.indicators.open(paths.indicators_path, std::ios::binary);
  if (!outputs.indicators) return Error{"cannot write " + paths.indicators_path};
  outputs.indicators << IndicatorCsvHeader() << "\n";
  return outputs;
}

// outcome.csv: one row saying whether the swarm survived, for sweeps to collect. It marks the run
// complete, so it is written under a temporary name and renamed: it exists whole or not at all.
Result<Ok> WriteOutcome(const RunSummary& summary) {
  const std::string temp = summary.outcome_path + ".tmp";
  std::ofstream csv(temp, std::ios::binary);
  csv << kOutcomeCsvHeader << "\n";
  if (summary.extinction_time) {
    csv << fmt::format("extinct,{},{},{},{}\n", *summary.extinction_time,
                       *summary.extinction_generation, summary.robots_with_genome_at_end,
                       summary.end_time);
  } else {
    csv << fmt::format("survived,,,{},{}\n", summary.robots_with_genome_at_end, summary.end_time);
  }
  csv.close();
  std::error_code ec;
  if (csv) std::filesystem::rename(temp, summary.outcome_path, ec);
  if (!csv || ec) {
    std::filesystem::remove(temp, ec);
    return Error{"cannot write " + summary.outcome_path};
  }
  return Ok{};
}

void SummariseEnd(const Simulation& sim, RunSummary* summary) {
  summary->end_time = sim.now();
  summary->robots_with_genome_at_end = sim.ActiveCount();
  if (const Time extinct = sim.extinction_time(); extinct >= 0) {
    summary->extinction_time = extinct;
    summary->extinction_generation = extinct == 0 ? 0 : (extinct - 1) / sim.world().lifetime_time();
  }
}

// The summary's paths of the files in options.out_dir.
RunSummary SummaryWithPaths(const RunDirectoryOptions& options) {
  const std::filesystem::path dir(options.out_dir);
  RunSummary summary;
  summary.indicators_path = (dir / kRunIndicatorsName).string();
  summary.scenario_path = (dir / kRunScenarioName).string();
  summary.outcome_path = (dir / kRunOutcomeName).string();
  if (options.write_log) summary.log_path = (dir / kRunLogName).string();
  return summary;
}

// Runs the simulation to its end into the open files: the held events first, then each
// indicators row as its generation completes.
void Simulate(Simulation& sim, HeldSink& held, OpenOutputs& outputs,
              const RunDirectoryOptions& options, RunSummary* summary) {
  const Clock::time_point start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const std::uint32_t generations = sim.world().spec().generations;
  // Rows are flushed as they complete, so a run that is stopped leaves every finished generation.
  IndicatorTracker tracker(sim.world().lifetime_time(),
                           CoverageCellCount(sim.world().width(), sim.world().height()),
                           [&](const GenerationRow& row) {
                             outputs.indicators << IndicatorCsvRow(row) << "\n";
                             outputs.indicators.flush();
                             ++summary->generations;
                             summary->last_generation_active = row.active_robots;
                             if (options.on_generation) {
                               options.on_generation(RunProgress{row, generations, elapsed()});
                             }
                           });
  FanOutSink sinks;
  sinks.Add(&tracker);
  if (outputs.log) sinks.Add(outputs.log.get());
  held.Release(&sinks);
  sim.Run();
  tracker.Finish();
  summary->seconds = elapsed();
  SummariseEnd(sim, summary);
}

}  // namespace

RunResult RunToDirectory(const ScenarioSpec& spec, std::uint64_t seed,
                         const RunDirectoryOptions& options) {
  Result<World> world = World::Compile(spec);
  if (!world) return BadInput(ScenarioError(options, world.error()));
  RunOptions run_options;
  run_options.seed = seed;
  run_options.pose_every = options.pose_every;
  HeldSink held;
  Result<std::unique_ptr<Simulation>> created =
      Simulation::Create(std::move(world.value()), run_options, &held);
  if (!created) return BadInput(ScenarioError(options, created.error()));
  Simulation& sim = **created;

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) {
    return BadInput("cannot create output directory " + options.out_dir + ": " + ec.message());
  }
  RunSummary summary = SummaryWithPaths(options);
  summary.robot_count = sim.world().spec().robot_count;
  Result<OpenOutputs> outputs = OpenRunFiles(sim, seed, options, summary);
  if (!outputs) return WriteFailed(outputs.error());
  Simulate(sim, held, *outputs, options, &summary);

  if (outputs->log) {
    if (Result<Ok> finished = outputs->log->Finish(); !finished) return WriteFailed(finished.error());
    summary.log_events = outputs->log->events_recorded();
    summary.log_bytes = outputs->log->bytes_written();
  }
  outputs->indicators.close();
  if (!outputs->indicators) return WriteFailed("error writing " + summary.indicators_path);
  // The simulation and its world go before outcome.csv is written, so that a run which fails
  // even while they are destroyed does not leave a directory that looks complete.
  created.value().reset();
  if (Result<Ok> written = WriteOutcome(summary); !written) return WriteFailed(written.error());
  return summary;
}

}  // namespace medea
