#include "replay/consensus_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>

#include "engine/world.h"

namespace medea {
namespace {

SwarmPoses PosesOf(const Simulation& sim) {
  const World& world = sim.world();
  SwarmPoses poses;
  poses.width = world.width();
  poses.height = world.height();
  poses.sun = world.spec().sun_positions[sim.sun_index()];
  const RobotTable& robots = sim.robots();
  for (RobotId r = 0; r < robots.count; ++r) {
    if (robots.active[r]) poses.active.push_back(robots.position[r]);
  }
  return poses;
}

std::string Fixed(double value) { return fmt::format("{:.6f}", value); }

// The times a log lets a generation be classified at: its end, and `stable` before it. A
// branch's log holds only the moments after its branch point (the earlier ones are its parent's).
struct ConsensusWindow {
  std::uint32_t generations;
  Time lifetime;
  Time stable_time;
  Time branch_time;  // -1: not a branch

  Time End(std::uint32_t g) const { return (Time{g} + 1) * lifetime; }
  Time Earlier(std::uint32_t g) const { return std::max<Time>(0, End(g) - stable_time); }
  bool InLog(std::uint32_t g) const { return Earlier(g) > branch_time; }
};

// The generations asked for (sorted, each once), or by default the ends of the sun periods and
// of the run that the log holds.
Result<std::vector<std::uint32_t>> ChooseGenerations(std::vector<std::uint32_t> asked,
                                                     std::uint32_t sun_switch_every,
                                                     const ConsensusWindow& window) {
  if (asked.empty()) {
    std::vector<std::uint32_t> ends =
        DefaultConsensusGenerations(window.generations, sun_switch_every);
    std::erase_if(ends, [&](std::uint32_t g) { return !window.InLog(g); });
    if (ends.empty()) return Error{"the run has no generation to classify"};
    return ends;
  }
  std::sort(asked.begin(), asked.end());
  asked.erase(std::unique(asked.begin(), asked.end()), asked.end());
  if (asked.back() >= window.generations) {
    return Error{fmt::format("--generations: {} is past the run's last generation, {}",
                             asked.back(), window.generations - 1)};
  }
  if (!window.InLog(asked.front())) {
    std::uint32_t first = asked.front();
    while (first < window.generations && !window.InLog(first)) ++first;
    return Error{fmt::format(
        "--generations: {} is before generation {}, the first this branch's log can classify "
        "(the generations before it are its parent's: classify them from the parent's log)",
        asked.front(), first)};
  }
  return asked;
}

// A run that stopped at extinction is classified once more, at the generation it stopped in,
// from the state it stopped with (what every later moment holds), unless that row is there.
void AddStopRow(Time stopped_at, Time lifetime, const SwarmPoses& at_stop,
                const ConsensusThresholds& thresholds, std::vector<ConsensusRow>* rows) {
  const auto g = static_cast<std::uint32_t>((stopped_at + lifetime - 1) / lifetime - 1);
  if (!rows->empty() && rows->back().generation == g) return;
  rows->push_back({g, stopped_at, ClassifySwarm(at_stop, at_stop, thresholds)});
}

}  // namespace

std::vector<std::uint32_t> DefaultConsensusGenerations(std::uint32_t generations,
                                                       std::uint32_t sun_switch_every) {
  std::vector<std::uint32_t> ends;
  if (generations == 0) return ends;
  if (sun_switch_every > 0) {
    for (std::uint32_t g = sun_switch_every; g < generations; g += sun_switch_every) {
      ends.push_back(g - 1);
    }
  }
  ends.push_back(generations - 1);
  return ends;
}

Result<ConsensusReport> RunConsensus(const ConsensusOptions& options) {
  Result<Ok> valid = CheckConsensusThresholds(options.thresholds);
  if (!valid) return Error{valid.error()};
  ConsensusReport report;
  Time stable_time = 0;
  Time lifetime = 0;
  std::vector<std::uint32_t> generations;
  const MomentChooser choose = [&](const World& world,
                                  const LogHeader& header) -> Result<std::vector<Time>> {
    const ScenarioSpec& spec = world.spec();
    report.arena_width = spec.width;
    report.arena_height = spec.height;
    if (spec.sun_positions.empty()) {
      report.has_sun = false;
      return Error{"the scenario has no sun: consensus classes are positions relative to it"};
    }
    lifetime = world.lifetime_time();
    stable_time = StepsToTime(static_cast<std::int64_t>(options.thresholds.stable * spec.lifetime));
    const ConsensusWindow window{spec.generations, lifetime, stable_time,
                                 header.is_branch() ? header.branch_time : Time{-1}};
    Result<std::vector<std::uint32_t>> chosen =
        ChooseGenerations(options.generations, spec.sun_switch_every_generations, window);
    if (!chosen) return Error{chosen.error()};
    generations = std::move(chosen.value());
    std::vector<Time> moments;
    for (std::uint32_t g : generations) {
      moments.push_back(window.End(g));
      moments.push_back(window.Earlier(g));
    }
    return moments;
  };
  std::map<Time, SwarmPoses> poses;  // ordered: keyed by time, iterated in time order
  std::optional<Time> stopped_at;  // a run stopped at extinction: the moments after it never ran
  const SampleCallback sample = [&](Time t, const Simulation& sim) {
    if (sim.Done() && t > sim.now() && !stopped_at) stopped_at = sim.now();
    poses[t] = PosesOf(sim);
    const RobotTable& robots = sim.robots();
    report.last_poses.clear();
    for (RobotId r = 0; r < robots.count; ++r) {
      report.last_poses.push_back({robots.position[r], robots.active[r] != 0});
    }
  };
  Result<SamplerOutcome> outcome = RerunAndSample(options.log_path, choose, sample);
  if (!report.has_sun && options.no_sun_is_empty) return report;
  if (!outcome) return Error{outcome.error()};
  report.rerun = std::move(outcome.value());
  report.generations_asked = static_cast<std::uint32_t>(generations.size());
  if (report.rerun.divergence) return report;
  for (std::uint32_t g : generations) {
    const Time end = (Time{g} + 1) * lifetime;
    const auto now = poses.find(end);
    const auto earlier = poses.find(std::max<Time>(0, end - stable_time));
    if (now == poses.end() || earlier == poses.end()) break;  // the log was cut before it
    if (stopped_at && end > *stopped_at) {
      AddStopRow(*stopped_at, lifetime, now->second, options.thresholds, &report.rows);
      break;
    }
    report.rows.push_back({g, end, ClassifySwarm(now->second, earlier->second, options.thresholds)});
  }
  return report;
}

std::string ConsensusCsv(const std::vector<ConsensusRow>& rows) {
  std::string csv =
      "generation,step,class,active,share_toward,share_middle,share_away,groups,"
      "largest_group_share,sun_distance_q1,sun_distance_median,sun_distance_q3\n";
  for (const ConsensusRow& row : rows) {
    const ConsensusMoment& m = row.moment;
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", row.generation, row.time / kStep,
                       ConsensusClassName(m.cls), m.active, Fixed(m.share_toward),
                       Fixed(m.share_middle), Fixed(m.share_away), m.groups,
                       Fixed(m.largest_group_share), Fixed(m.distance_q1),
                       Fixed(m.distance_median), Fixed(m.distance_q3));
  }
  return csv;
}

std::string ConsensusVerdict(const std::string& log_path, const ConsensusReport& report) {
  if (report.rows.empty()) return fmt::format("{}: no moment classified", log_path);
  const ConsensusRow& last = report.rows.back();
  std::string classes;
  for (const ConsensusRow& row : report.rows) {
    classes += fmt::format("{}{} at {}", classes.empty() ? "" : ", ",
                           ConsensusClassName(row.moment.cls), row.generation);
  }
  return fmt::format("{}: {} (generation {}, {} active, {:.0f}% near the sun); {}", log_path,
                     ConsensusClassName(last.moment.cls), last.generation, last.moment.active,
                     100.0 * last.moment.share_toward, classes);
}

}  // namespace medea
