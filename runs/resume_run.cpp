// ResumeInDirectory (runs/run_to_directory.h): a run stopped or killed goes on from the last good
// snapshot of its log, to the very bytes an uninterrupted run writes.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/simulation.h"
#include "events/log_reader.h"
#include "runs/run_directory.h"
#include "runs/run_session.h"
#include "scenario/scenario_parse.h"

namespace medea {
namespace {

RunError BadInput(std::string message) { return RunError{RunFailure::kBadInput, std::move(message)}; }
RunError WriteFailed(std::string message) {
  return RunError{RunFailure::kWriteFailed, std::move(message)};
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Why the directory's run cannot be resumed, or an empty string.
std::string Refusal(const std::filesystem::path& dir, const LogIndex& index) {
  const LogHeader& header = index.header;
  // A log with its trailer but no outcome.csv beside it: killed in the last moments, after the
  // log was closed. It goes on from its last snapshot like any other, to the same files.
  if (index.status.end == LogEnd::kComplete && std::filesystem::exists(dir / kRunOutcomeName)) {
    return fmt::format("the run in {} is complete: nothing to resume", dir.string());
  }
  if (header.is_branch()) {
    // Its indicators.csv starts with the parent's rows, which its own log cannot give again.
    return fmt::format("{} holds a branch of another log (from generation {}), which cannot be "
                       "resumed: make the branch again (medea run --from PARENT --at {})",
                       dir.string(), header.branch_generation, header.branch_generation);
  }
  if (header.engine_version != kEngineVersion) {
    return fmt::format("{} was written by medea engine {}, this is {}: resume it with that medea",
                       (dir / kRunLogName).string(), header.engine_version, kEngineVersion);
  }
  if (!std::filesystem::exists(dir / kRunScenarioName)) {
    return fmt::format("{} is missing: a run writes it before anything else, so this directory "
                       "is not as a stopped run left it, and cannot be resumed",
                       (dir / kRunScenarioName).string());
  }
  if (ReadText(dir / kRunScenarioName) != header.scenario_text) {
    return fmt::format("{} is not the scenario its log was run from: this directory holds "
                       "files of two runs, and cannot be resumed",
                       (dir / kRunScenarioName).string());
  }
  if (index.snapshots.empty()) {
    return fmt::format("{} has no snapshot to resume from: the run stopped before its first; "
                       "run it again",
                       (dir / kRunLogName).string());
  }
  return "";
}

struct Restored {
  std::unique_ptr<Simulation> sim;
  SnapshotInfo snapshot;
};

// The simulation from the latest snapshot that reads and restores, passing over damaged ones.
Result<Restored> RestoreLatest(LogReader& reader, const LogIndex& index, const World& world,
                               EventSink* sink, std::string* note) {
  RunOptions run_options;
  run_options.seed = index.header.seed;
  run_options.pose_every = index.header.pose_every;
  std::string passed_over;
  for (auto it = index.snapshots.rbegin(); it != index.snapshots.rend(); ++it) {
    Result<SnapshotContents> contents = reader.ReadSnapshot(*it);
    Result<std::unique_ptr<Simulation>> sim =
        contents.ok() ? Simulation::Restore(world, run_options, sink, contents->state)
                      : Result<std::unique_ptr<Simulation>>(Error{contents.error()});
    if (sim.ok()) {
      if (note != nullptr) *note = passed_over;
      return Restored{std::move(sim.value()), *it};
    }
    passed_over += fmt::format("passed over a damaged snapshot (at step {}): {}\n",
                               it->time / kStep, sim.error());
  }
  return Error{passed_over + "no snapshot of the log could be restored"};
}

}  // namespace

RunResult ResumeInDirectory(const RunDirectoryOptions& options, std::string* note) {
  const std::filesystem::path dir(options.out_dir);
  const std::string log_path = (dir / kRunLogName).string();
  if (!std::filesystem::exists(log_path)) {
    return BadInput(fmt::format("{} does not exist: nothing to resume (was the run made with "
                                "--no-log?)", log_path));
  }
  std::error_code size_error;
  if (std::filesystem::file_size(log_path, size_error) == 0 && !size_error) {
    // Killed between creating the log and writing its header.
    return BadInput(fmt::format("{} is empty, so it has no snapshot to resume from: the run "
                                "stopped before writing anything; run it again", log_path));
  }
  Result<LogIndex> index = IndexLog(log_path);
  if (!index.ok()) return BadInput(index.error());
  if (std::string why = Refusal(dir, *index); !why.empty()) return BadInput(why);
  ScenarioSource source;
  source.text = index->header.scenario_text;
  source.name = log_path;
  Result<ScenarioSpec> spec = ParseScenario(source);
  if (!spec.ok()) return BadInput(spec.error());
  Result<World> world = World::Compile(*spec);
  if (!world.ok()) return BadInput(log_path + ": " + world.error());

  Result<std::unique_ptr<LogReader>> reader = LogReader::Open(log_path);
  if (!reader.ok()) return BadInput(reader.error());
  FanOutSink sinks;
  std::string passed_over;
  Result<Restored> restored = RestoreLatest(**reader, *index, *world, &sinks, &passed_over);
  if (!restored.ok()) return BadInput(log_path + ": " + restored.error());
  if (note != nullptr) {
    // Reading stopped at a damaged frame: what follows it is lost, and cut with it.
    if (index->status.end == LogEnd::kCorrupt) {
      *note = fmt::format("{}; resuming from the last snapshot before it\n",
                          index->status.message);
    }
    *note += passed_over;
  }
  Simulation& sim = *restored->sim;
  const SnapshotInfo& snapshot = restored->snapshot;

  // indicators.csv again, from the events before the snapshot; then the log, cut there.
  RunSummary summary = SummaryWithPaths(options);
  summary.robot_count = spec->robot_count;
  summary.seed = index->header.seed;
  summary.start_time = snapshot.time;
  OpenOutputs outputs;
  outputs.indicators.open(summary.indicators_path, std::ios::binary | std::ios::trunc);
  if (!outputs.indicators) return WriteFailed("cannot write " + summary.indicators_path);
  outputs.indicators << IndicatorCsvHeader() << "\n";
  const Clock::time_point start = Clock::now();
  std::unique_ptr<IndicatorTracker> tracker = RowWriter(sim, outputs, options, &summary, start);
  if (Result<Ok> replayed = ReplayPrefix(log_path, snapshot, *tracker); !replayed.ok()) {
    return BadInput(replayed.error());
  }
  Result<std::unique_ptr<LogWriter>> log = LogWriter::Continue(
      log_path, snapshot.offset, snapshot.events_before, snapshot.frames_before);
  if (!log.ok()) return WriteFailed(log.error());
  outputs.log = std::move(log.value());
  sinks.Add(tracker.get());
  sinks.Add(outputs.log.get());

  const SimulateEnd end = Simulate(sim, outputs, options, snapshot.time);
  if (end.stopped) return StoppedRun(outputs, end, sim, options);
  tracker->Finish();
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return FinishRun(std::move(restored->sim), outputs, std::move(summary));
}

}  // namespace medea
