#include "replay/rerun.h"

#include <fmt/format.h>

#include "common/check.h"
#include "replay/log_comparer.h"
#include "scenario/scenario_parse.h"
#include "scenario/scenario_text.h"

namespace medea {

LogRerun::~LogRerun() = default;

Result<std::unique_ptr<LogRerun>> LogRerun::Open(const std::string& log_path,
                                                 const std::vector<std::string>& overrides) {
  Result<std::unique_ptr<LogReader>> opened = LogReader::Open(log_path);
  if (!opened) return Error{opened.error()};
  std::unique_ptr<LogRerun> rerun(new LogRerun());
  rerun->reader_ = std::move(opened.value());
  rerun->header_ = rerun->reader_->header();
  rerun->log_path_ = log_path;
  const LogHeader& header = rerun->header_;

  const std::uint64_t hash = ScenarioTextHash(header.scenario_text);
  if (hash != header.scenario_hash) {
    return Error{fmt::format(
        "{}: the header's scenario hash 0x{:016x} does not match its scenario text (0x{:016x})",
        log_path, header.scenario_hash, hash)};
  }
  rerun->scenario_name_ = log_path + " (header scenario)";
  ScenarioSource source;
  source.text = header.scenario_text;
  source.name = rerun->scenario_name_;
  source.overrides = overrides;
  Result<ScenarioSpec> spec = ParseScenario(source);
  if (!spec) return Error{spec.error()};
  Result<World> world = World::Compile(*spec);
  if (!world) return Error{fmt::format("{}: {}", rerun->scenario_name_, world.error())};
  rerun->world_.emplace(std::move(world.value()));
  return rerun;
}

namespace {

// The state a branch log starts with: its first frame, the snapshot at the branch time.
Result<std::vector<std::uint8_t>> BranchState(const std::string& log_path, const LogHeader& header) {
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open(log_path);
  if (!reader) return Error{reader.error()};
  FrameInfo frame;
  (*reader)->SkipFrame(&frame);  // steps over the snapshot that opens the log
  const std::vector<SnapshotInfo>& snapshots = (*reader)->snapshots();
  if (snapshots.empty() || snapshots.front().events_before != 0 ||
      snapshots.front().time != header.branch_time) {
    return Error{log_path + ": a branch log must start with the snapshot at its branch time"};
  }
  Result<SnapshotContents> contents = (*reader)->ReadSnapshot(snapshots.front());
  if (!contents) return Error{contents.error()};
  return std::move(contents->state);
}

}  // namespace

Result<Ok> LogRerun::Start(EventSink* observer) {
  MEDEA_CHECK(simulation_ == nullptr);
  comparer_ = std::make_unique<LogComparer>(reader_.get(), observer, 0, header_.is_branch());
  RunOptions run_options;
  run_options.seed = header_.seed;
  run_options.pose_every = header_.pose_every;
  // A branch goes on from the state its log starts with; any other log from the start.
  Result<std::unique_ptr<Simulation>> sim = Error{""};
  if (header_.is_branch()) {
    Result<std::vector<std::uint8_t>> state = BranchState(log_path_, header_);
    if (!state) return Error{state.error()};
    sim = Simulation::Restore(*world_, run_options, comparer_.get(), *state);
  } else {
    sim = Simulation::Create(*world_, run_options, comparer_.get());
  }
  if (!sim) return Error{fmt::format("{}: {}", scenario_name_, sim.error())};
  simulation_ = std::move(sim.value());
  return Ok{};
}

bool LogRerun::RunUntil(Time limit) {
  if (comparer_->stopped()) return false;
  const bool more = simulation_->RunUntil(limit);
  return more && !comparer_->stopped();
}

void LogRerun::Finish() { comparer_->FinishRun(); }

bool LogRerun::stopped() const { return comparer_->stopped(); }

const DivergenceFinder& LogRerun::finder() const { return comparer_->finder(); }

}  // namespace medea
