// BranchToDirectory (runs/run_to_directory.h): a what-if run that goes on from a snapshot of
// another run's log, with some scenario keys changed.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "engine/simulation.h"
#include "events/log_hash.h"
#include "events/log_reader.h"
#include "runs/run_directory.h"
#include "runs/run_session.h"
#include "scenario/scenario_parse.h"
#include "scenario/scenario_text.h"

namespace medea {
namespace {

RunError BadInput(std::string message) { return RunError{RunFailure::kBadInput, std::move(message)}; }
RunError WriteFailed(std::string message) {
  return RunError{RunFailure::kWriteFailed, std::move(message)};
}

struct BranchPoint {
  SnapshotInfo snapshot;
  SnapshotContents contents;
};

// The last snapshot of the parent at or before generation `at` that reads, passing over damaged
// ones (each noted).
Result<BranchPoint> FindBranchPoint(const std::string& parent, const LogIndex& index,
                                    std::uint32_t at, std::string* note) {
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open(parent);
  if (!reader.ok()) return Error{reader.error()};
  std::optional<std::uint32_t> first_generation;
  for (auto it = index.snapshots.rbegin(); it != index.snapshots.rend(); ++it) {
    Result<SnapshotContents> contents = (*reader)->ReadSnapshot(*it);
    if (!contents.ok()) {
      *note += fmt::format("passed over a damaged snapshot (at step {}): {}\n", it->time / kStep,
                           contents.error());
      continue;
    }
    first_generation = contents->generation;
    if (contents->generation <= at) return BranchPoint{*it, std::move(contents.value())};
  }
  if (!first_generation) {
    return Error{fmt::format("{} has no snapshot to branch from (see run.snapshot_every)", parent)};
  }
  return Error{fmt::format(
      "{} has no snapshot at or before generation {}: its first is at generation {}; branch "
      "there or later, or run the changed scenario from the start (medea run with its --seed "
      "and --set)",
      parent, at, *first_generation)};
}

// --at names a moment of the parent's run: a generation's start, or its end (to go on longer).
Result<Ok> CheckBranchGeneration(const BranchSpec& branch, const LogHeader& parent) {
  const std::string name = branch.parent_log + " (header scenario)";  // outlives the source
  ScenarioSource source;
  source.text = parent.scenario_text;
  source.name = name;
  Result<ScenarioSpec> spec = ParseScenario(source);
  if (!spec.ok()) return Error{spec.error()};
  if (branch.at_generation > spec->generations) {
    return Error{fmt::format("--at {} is past the end of the parent's run: it has {} generations "
                             "(0 to {})",
                             branch.at_generation, spec->generations, spec->generations - 1)};
  }
  return Ok{};
}

// What the parent log lost, when it is not whole: its snapshots after that point are not found.
std::string ParentLogDamage(const std::string& parent, const LogStatus& status) {
  if (status.end == LogEnd::kTruncated) {
    return fmt::format("{} is truncated at offset {}: snapshots after it are lost", parent,
                       status.offset);
  }
  if (status.end == LogEnd::kCorrupt) {
    return fmt::format("{} is corrupt at offset {} ({}): snapshots after it cannot be read",
                       parent, status.offset, status.message);
  }
  return "";
}

// The parent's scenario with the branch's overrides, checked to go on past the branch point.
Result<ScenarioSpec> BranchScenario(const BranchSpec& branch, const LogHeader& parent) {
  const std::string name = branch.parent_log + " (header scenario)";
  ScenarioSource source;
  source.text = parent.scenario_text;
  source.name = name;
  source.overrides = branch.overrides;
  return ParseScenario(source);
}

LogHeader BranchHeader(const ScenarioSpec& spec, const LogHeader& parent, std::uint64_t parent_hash,
                       const SnapshotContents& at) {
  LogHeader header;
  header.engine_version = kEngineVersion;
  header.scenario_text = CanonicalScenarioText(spec);
  header.scenario_hash = ScenarioTextHash(header.scenario_text);
  header.seed = parent.seed;
  header.pose_every = parent.pose_every;
  header.parent_log_hash = parent_hash;
  header.branch_time = at.time;
  header.branch_generation = at.generation;
  return header;
}

// Why the branch cannot be written into options.out_dir, or "".
std::string OutputRefusal(const BranchSpec& branch, const RunDirectoryOptions& options) {
  std::error_code ec;
  const std::filesystem::path log = std::filesystem::path(options.out_dir) / kRunLogName;
  if (std::filesystem::exists(log, ec) && std::filesystem::equivalent(log, branch.parent_log, ec)) {
    return fmt::format("{} would overwrite the parent log {}: give the branch another --out",
                       options.out_dir, branch.parent_log);
  }
  return "";
}

Result<OpenOutputs> OpenBranchFiles(const LogHeader& header, const RunSummary& paths) {
  OpenOutputs outputs;
  std::error_code removed;
  std::filesystem::remove(paths.outcome_path, removed);  // never looks complete before it is
  Result<std::unique_ptr<LogWriter>> writer = LogWriter::Create(paths.log_path, header);
  if (!writer) return Error{writer.error()};
  outputs.log = std::move(writer.value());
  std::ofstream scenario(paths.scenario_path, std::ios::binary);
  scenario << header.scenario_text;
  if (!scenario) return Error{"cannot write " + paths.scenario_path};
  outputs.indicators.open(paths.indicators_path, std::ios::binary | std::ios::trunc);
  if (!outputs.indicators) return Error{"cannot write " + paths.indicators_path};
  outputs.indicators << IndicatorCsvHeader() << "\n";
  return outputs;
}

}  // namespace

RunResult BranchToDirectory(const BranchSpec& branch, const RunDirectoryOptions& options,
                            std::string* note) {
  Result<LogIndex> index = IndexLog(branch.parent_log);
  if (!index.ok()) return BadInput(index.error());
  const LogHeader& parent = index->header;
  if (parent.is_branch()) {
    return BadInput(fmt::format("{} is itself a branch (from generation {}): branch from its "
                                "parent instead", branch.parent_log, parent.branch_generation));
  }
  if (std::string why = OutputRefusal(branch, options); !why.empty()) return BadInput(why);
  Result<ScenarioSpec> spec = BranchScenario(branch, parent);
  if (!spec.ok()) return BadInput(spec.error());
  Result<World> world = World::Compile(*spec);
  if (!world.ok()) return BadInput(branch.parent_log + ": " + world.error());
  if (Result<Ok> fits = CheckBranchGeneration(branch, parent); !fits.ok()) {
    return BadInput(fits.error());
  }
  const std::string damage = ParentLogDamage(branch.parent_log, index->status);
  std::string passed_over;
  Result<BranchPoint> point = FindBranchPoint(branch.parent_log, *index, branch.at_generation,
                                              &passed_over);
  if (note != nullptr) *note = passed_over;
  if (!point.ok()) return BadInput(point.error() + (damage.empty() ? "" : "; " + damage));
  if (note != nullptr && !damage.empty()) *note = damage + "\n" + *note;
  const Time at = point->contents.time;
  if (world->end_time() <= at) {
    return BadInput(fmt::format("the branch point (generation {}) is at or past the end of the "
                                "changed scenario's run ({} generations)",
                                point->contents.generation, spec->generations));
  }
  RunOptions run_options;
  run_options.seed = parent.seed;
  run_options.pose_every = parent.pose_every;
  FanOutSink sinks;
  Result<std::unique_ptr<Simulation>> restored =
      Simulation::Restore(std::move(world.value()), run_options, &sinks, point->contents.state);
  if (!restored.ok()) {
    return BadInput(fmt::format("the state at generation {} does not fit the changed scenario "
                                "({}): a branch cannot change what sizes the state (robots, "
                                "food items, the controller, the arena)",
                                point->contents.generation, restored.error()));
  }
  Simulation& sim = **restored;
  Result<std::uint64_t> parent_hash = LogFileHash(branch.parent_log);
  if (!parent_hash.ok()) return BadInput(parent_hash.error());

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) return BadInput("cannot create output directory " + options.out_dir + ": " + ec.message());
  RunSummary summary = SummaryWithPaths(options);
  summary.robot_count = spec->robot_count;
  summary.seed = parent.seed;
  summary.start_time = at;
  Result<OpenOutputs> outputs =
      OpenBranchFiles(BranchHeader(*spec, parent, *parent_hash, point->contents), summary);
  if (!outputs.ok()) return WriteFailed(outputs.error());

  // indicators.csv holds the parent's rows before the branch point, then the branch's own.
  const Clock::time_point start = Clock::now();
  std::unique_ptr<IndicatorTracker> tracker = RowWriter(sim, *outputs, options, &summary, start);
  if (Result<Ok> replayed = ReplayPrefix(branch.parent_log, point->snapshot, *tracker);
      !replayed.ok()) {
    return BadInput(replayed.error());
  }
  sinks.Add(tracker.get());
  sinks.Add(outputs->log.get());
  // The branch log starts with the state it goes on from, so that it verifies on its own.
  if (!IsSnapshotPoint(sim.world(), at)) WriteSnapshot(sim, *outputs, at);
  RunDirectoryOptions run = options;
  run.after_stop = fmt::format("a branch cannot be resumed: make it again (medea run --from {} "
                               "--at {})", branch.parent_log, branch.at_generation);
  const SimulateEnd end = Simulate(sim, *outputs, run, at);
  if (end.stopped) return StoppedRun(*outputs, end, sim, run);
  tracker->Finish();
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return FinishRun(std::move(restored.value()), *outputs, std::move(summary));
}

}  // namespace medea
