#include "runs/run_to_directory.h"

#include <filesystem>
#include <memory>
#include <vector>

#include "engine/simulation.h"
#include "engine/world.h"
#include "events/event_sink.h"
#include "events/log_writer.h"
#include "runs/run_directory.h"
#include "runs/run_session.h"
#include "scenario/scenario_text.h"

namespace medea {
namespace {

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
  summary.seed = seed;
  Result<OpenOutputs> outputs = OpenRunFiles(sim, seed, options, summary);
  if (!outputs) return WriteFailed(outputs.error());

  const Clock::time_point start = Clock::now();
  std::unique_ptr<IndicatorTracker> tracker = RowWriter(sim, *outputs, options, &summary, start);
  FanOutSink sinks;
  sinks.Add(tracker.get());
  if (outputs->log) sinks.Add(outputs->log.get());
  held.Release(&sinks);
  const SimulateEnd end = Simulate(sim, *outputs, options, -1);
  if (end.stopped) return StoppedRun(*outputs, end, sim, options);
  tracker->Finish();
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return FinishRun(std::move(created.value()), *outputs, std::move(summary));
}

}  // namespace medea
