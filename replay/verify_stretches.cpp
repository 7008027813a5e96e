#include "replay/verify_stretches.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "engine/simulation.h"
#include "events/log_reader.h"
#include "replay/log_comparer.h"
#include "scenario/scenario_parse.h"

namespace medea {
namespace {

struct LogPlan {
  LogIndex index;
  std::optional<World> world;
  RunOptions run_options;
};

// The stretch's result: how far its events matched, and how reading its part of the log ended.
struct StretchResult {
  std::optional<Divergence> divergence;
  std::uint64_t events_matched = 0;
  std::uint64_t checkpoints_matched = 0;
  LogStatus log_status;
  std::string error;  // a snapshot that does not read or restore
};

// Stretch s runs from snapshot s - 1 (the start, for s == 0) to snapshot `last` (the end of the
// log, when `last` is the number of snapshots).
StretchResult VerifyStretches(const std::string& path, const LogPlan& plan, std::size_t first,
                              std::size_t last) {
  StretchResult result;
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open(path);
  if (!reader.ok()) {
    result.error = reader.error();
    return result;
  }
  const std::vector<SnapshotInfo>& snapshots = plan.index.snapshots;
  std::uint64_t first_event = 0;
  std::vector<std::uint8_t> state;
  if (first > 0) {
    const SnapshotInfo& from = snapshots[first - 1];
    Result<SnapshotContents> contents = (*reader)->ReadSnapshot(from);
    if (!contents.ok()) {
      result.error = contents.error();
      return result;
    }
    state = std::move(contents->state);
    first_event = from.events_before;
    (*reader)->Seek(FrameAfter(plan.index, from));
  }
  LogComparer comparer(reader->get(), nullptr, first_event, first > 0);
  Result<std::unique_ptr<Simulation>> sim =
      first == 0 ? Simulation::Create(*plan.world, plan.run_options, &comparer)
                 : Simulation::Restore(*plan.world, plan.run_options, &comparer, state);
  if (!sim.ok()) {
    result.error = fmt::format("{}: {}", path, sim.error());
    return result;
  }
  Simulation& simulation = **sim;
  const bool to_end = last >= snapshots.size();
  if (!to_end) {
    simulation.RunThroughCheckpoint(snapshots[last].time);
  }
  // To the end (or on past the stretch, when its events ran short, until that shows).
  const Time lifetime = plan.world->lifetime_time();
  const std::uint64_t end_event = to_end ? ~std::uint64_t{0} : snapshots[last].events_before;
  for (Time limit = simulation.now() + lifetime;
       !comparer.stopped() && comparer.finder().next_index() < end_event &&
       simulation.RunUntil(limit);
       limit += lifetime) {
  }
  if (!comparer.stopped() && comparer.finder().next_index() < end_event) comparer.FinishRun();
  result.divergence = comparer.finder().divergence();
  result.events_matched = comparer.finder().events_matched();
  result.checkpoints_matched = comparer.finder().checkpoints_matched();
  result.log_status = (*reader)->status();
  return result;
}

Result<LogPlan> Plan(const std::string& path) {
  Result<LogIndex> index = IndexLog(path);
  if (!index.ok()) return Error{index.error()};
  LogPlan plan;
  plan.index = std::move(index.value());
  const LogHeader& header = plan.index.header;
  const std::string name = path + " (header scenario)";
  ScenarioSource source;
  source.text = header.scenario_text;
  source.name = name;
  Result<ScenarioSpec> spec = ParseScenario(source);
  if (!spec.ok()) return Error{spec.error()};
  Result<World> world = World::Compile(*spec);
  if (!world.ok()) return Error{fmt::format("{}: {}", name, world.error())};
  plan.world.emplace(std::move(world.value()));
  plan.run_options.seed = header.seed;
  plan.run_options.pose_every = header.pose_every;
  return plan;
}

// A branch log has no stretch before its first snapshot: its events begin there.
std::size_t FirstStretch(const LogPlan& plan) { return plan.index.header.is_branch() ? 1 : 0; }

// A window must name generations of this log: the run's, and in a branch's log the branch's
// (its earlier generations were run by its parent).
// The last generation the log holds: the scenario's, or, when a complete log ends earlier (the
// run stopped at extinction), the one its last events end.
std::int64_t LastGeneration(const LogPlan& plan) {
  const World& world = *plan.world;
  const std::vector<FrameInfo>& frames = plan.index.frames;
  if (plan.index.status.end != LogEnd::kComplete || frames.empty() ||
      frames.back().last_time >= world.end_time()) {
    return std::int64_t{world.spec().generations} - 1;
  }
  const Time lifetime = world.lifetime_time();
  return std::max<std::int64_t>(0, (frames.back().last_time + lifetime - 1) / lifetime - 1);
}

Result<Ok> CheckWindow(const LogPlan& plan, const ParallelVerifyOptions& options) {
  const std::int64_t last = LastGeneration(plan);
  const LogHeader& header = plan.index.header;
  const std::int64_t first = header.is_branch() ? std::int64_t{header.branch_generation} : 0;
  for (const auto& [flag, g] : {std::pair{"--from", options.from_generation},
                                std::pair{"--to", options.to_generation}}) {
    if (g > last) {
      return Error{fmt::format("{} {} is past the run's last generation, {}", flag, g, last)};
    }
    if (g >= 0 && g < first) {
      return Error{fmt::format(
          "{} {} is before generation {}, where this branch starts (the generations before it "
          "are its parent's: verify the parent's log for them)",
          flag, g, first)};
    }
  }
  return Ok{};
}

// The stretches [first, last] a window covers.
std::pair<std::size_t, std::size_t> Window(const LogPlan& plan,
                                           const ParallelVerifyOptions& options) {
  const std::vector<SnapshotInfo>& snapshots = plan.index.snapshots;
  const Time generation = plan.world->lifetime_time();
  std::size_t first = FirstStretch(plan);
  std::size_t last = snapshots.size();
  for (std::size_t s = 0; s < snapshots.size(); ++s) {
    if (options.from_generation >= 0 && snapshots[s].time <= options.from_generation * generation) {
      first = s + 1;
    }
    if (options.to_generation >= 0 && last == snapshots.size() &&
        snapshots[s].time >= (options.to_generation + 1) * generation) {
      last = s;
    }
  }
  return {first, last};
}

}  // namespace

Result<VerifyReport> VerifyLogInStretches(const std::string& log_path,
                                          const ParallelVerifyOptions& options) {
  Result<LogPlan> planned = Plan(log_path);
  if (!planned.ok()) return Error{planned.error()};
  const LogPlan& plan = *planned;
  if (plan.index.snapshots.empty() && plan.index.header.is_branch()) {
    return Error{log_path + ": a branch log must start with the snapshot at its branch time"};
  }
  Result<Ok> window_valid = CheckWindow(plan, options);
  if (!window_valid) return Error{fmt::format("{}: {}", log_path, window_valid.error())};
  // Plain variables, not a structured binding: the threads' lambda captures them.
  const std::pair<std::size_t, std::size_t> window = Window(plan, options);
  const std::size_t first = window.first;
  const std::size_t last = window.second;
  const std::size_t count = last - first + 1;
  std::vector<StretchResult> results(count);
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> first_divergent{count};
  const auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      if (i > first_divergent) continue;  // a stretch before it diverged already
      results[i] = VerifyStretches(log_path, plan, first + i, first + i);
      if (results[i].divergence || !results[i].error.empty()) {
        std::size_t seen = first_divergent;
        while (i < seen && !first_divergent.compare_exchange_weak(seen, i)) {
        }
      }
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 1; t < std::max(1u, options.jobs) && t < count; ++t) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();

  VerifyReport report;
  report.header = plan.index.header;
  const std::vector<SnapshotInfo>& snapshots = plan.index.snapshots;
  if (first > FirstStretch(plan) || last < snapshots.size()) {
    report.window = {first > 0 ? snapshots[first - 1].time : 0,
                     last < snapshots.size() ? snapshots[last].time : plan.world->end_time()};
  }
  report.engine_version_differs = report.header.engine_version != kEngineVersion;
  std::uint64_t matched = 0;
  std::uint64_t checkpoints = 0;
  for (std::size_t i = 0; i < count; ++i) {
    StretchResult r = std::move(results[i]);
    if (!r.error.empty()) return Error{r.error};
    if (r.divergence && i > 0) {
      // Again with the stretch before it, for the serial verify's context and last checkpoint.
      matched -= results[i - 1].events_matched;
      checkpoints -= results[i - 1].checkpoints_matched;
      r = VerifyStretches(log_path, plan, first + i - 1, first + i);
      if (!r.error.empty()) return Error{r.error};
    }
    matched += r.events_matched;
    checkpoints += r.checkpoints_matched;
    report.log_status = r.log_status;
    if (r.divergence) {
      report.divergence = std::move(r.divergence);
      break;
    }
    results[i] = std::move(r);
  }
  report.events_matched = matched;
  report.checkpoints_matched = checkpoints;
  return report;
}

}  // namespace medea
