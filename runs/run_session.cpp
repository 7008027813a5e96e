#include "runs/run_session.h"

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <vector>

#include "engine/coverage_map.h"
#include "runs/run_directory.h"

namespace medea {
namespace {

RunError WriteFailed(std::string message) {
  return RunError{RunFailure::kWriteFailed, std::move(message)};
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

std::uint32_t GenerationAt(const World& world, Time t) {
  return static_cast<std::uint32_t>(t / world.lifetime_time());
}

}  // namespace

void WriteSnapshot(Simulation& sim, OpenOutputs& outputs, Time t) {
  if (outputs.log) outputs.log->WriteSnapshot(t, GenerationAt(sim.world(), t), sim.SaveState());
}

Result<Ok> ReplayPrefix(const std::string& log_path, const SnapshotInfo& snapshot,
                        EventSink& sink) {
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open(log_path);
  if (!reader.ok()) return Error{reader.error()};
  FrameInfo frame;
  std::vector<Event> events;
  std::uint64_t count = 0;
  while (count < snapshot.events_before && (*reader)->ReadFrame(&frame, &events)) {
    for (const Event& e : events) sink.Record(e);
    count += events.size();
  }
  if (count != snapshot.events_before) {
    return Error{fmt::format("{}: could not read the events before the snapshot", log_path)};
  }
  return Ok{};
}

RunSummary SummaryWithPaths(const RunDirectoryOptions& options) {
  const std::filesystem::path dir(options.out_dir);
  RunSummary summary;
  summary.indicators_path = (dir / kRunIndicatorsName).string();
  summary.scenario_path = (dir / kRunScenarioName).string();
  summary.outcome_path = (dir / kRunOutcomeName).string();
  if (options.write_log) summary.log_path = (dir / kRunLogName).string();
  return summary;
}

std::unique_ptr<IndicatorTracker> RowWriter(const Simulation& sim, OpenOutputs& outputs,
                                            const RunDirectoryOptions& options,
                                            RunSummary* summary, Clock::time_point start) {
  const std::uint32_t generations = sim.world().spec().generations;
  const std::uint32_t robots = sim.world().spec().robot_count;
  // Rows are flushed as they complete, so a run that is stopped leaves every finished generation.
  return std::make_unique<IndicatorTracker>(
      sim.world().lifetime_time(), CoverageCellCount(sim.world().width(), sim.world().height()),
      [&outputs, &options, summary, start, generations, robots](const GenerationRow& row) {
        outputs.indicators << IndicatorCsvRow(row) << "\n";
        outputs.indicators.flush();
        ++summary->generations;
        summary->last_generation_active = row.active_robots;
        if (options.on_generation) {
          const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
          options.on_generation(RunProgress{row, generations, robots, elapsed});
        }
      });
}

bool IsSnapshotPoint(const World& world, Time t) {
  const std::uint32_t every = world.spec().snapshot_every;
  if (every == 0 || t <= 0) return false;
  const Time interval = static_cast<Time>(every) * world.lifetime_time();
  return t / interval > (t - world.checkpoint_period()) / interval;
}

SimulateEnd Simulate(Simulation& sim, OpenOutputs& outputs, const RunDirectoryOptions& options,
                     Time resumed_at) {
  const World& world = sim.world();
  const Time period = world.checkpoint_period();
  const auto stop = [&] { return options.stop_signal != nullptr ? *options.stop_signal : 0; };
  Time t = resumed_at < 0 ? period : resumed_at;
  bool at_checkpoint = resumed_at >= 0;
  for (;;) {
    if (at_checkpoint) {
      // Once the swarm is extinct the rest of the run changes nothing worth resuming for.
      const bool snapshot = IsSnapshotPoint(world, t) && sim.extinction_time() < 0;
      if (snapshot) WriteSnapshot(sim, outputs, t);
      if (const int signal = stop(); signal != 0) {
        if (!snapshot) WriteSnapshot(sim, outputs, t);
        return SimulateEnd{true, signal, t};
      }
      t += period;
    }
    if (!sim.RunThroughCheckpoint(t)) break;
    at_checkpoint = true;
  }
  return SimulateEnd{};
}

RunResult FinishRun(std::unique_ptr<Simulation> sim, OpenOutputs& outputs, RunSummary summary) {
  SummariseEnd(*sim, &summary);
  if (outputs.log) {
    if (Result<Ok> finished = outputs.log->Finish(); !finished) return WriteFailed(finished.error());
    summary.log_events = outputs.log->events_recorded();
    summary.log_bytes = outputs.log->bytes_written();
  }
  outputs.indicators.close();
  if (!outputs.indicators) return WriteFailed("error writing " + summary.indicators_path);
  // The simulation and its world go before outcome.csv is written, so that a run which fails
  // even while they are destroyed does not leave a directory that looks complete.
  sim.reset();
  if (Result<Ok> written = WriteOutcome(summary); !written) return WriteFailed(written.error());
  return summary;
}

RunResult StoppedRun(OpenOutputs& outputs, const SimulateEnd& end, const Simulation& sim,
                     const RunDirectoryOptions& options) {
  std::string where = fmt::format("generation {}", GenerationAt(sim.world(), end.time));
  if (outputs.log) {
    const bool ok = outputs.log->ok();
    outputs.log.reset();  // closes the file without a trailer: the log reads as unfinished
    outputs.indicators.close();
    if (!ok) return WriteFailed("stopped, but the log could not be written");
    const std::string next = options.after_stop.empty()
                                 ? "resume with: medea run --resume " + options.out_dir
                                 : options.after_stop;
    return RunError{RunFailure::kStopped,
                    fmt::format("stopped by {} at {}, after a snapshot; {}", strsignal(end.signal),
                                where, next),
                    end.signal};
  }
  outputs.indicators.close();
  return RunError{RunFailure::kStopped,
                  fmt::format("stopped by {} at {}; the run writes no log, so it cannot be resumed",
                              strsignal(end.signal), where),
                  end.signal};
}

}  // namespace medea
