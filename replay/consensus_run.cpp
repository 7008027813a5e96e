#include "replay/consensus_run.h"

#include <fmt/format.h>

#include <map>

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
  std::vector<std::uint32_t> generations = options.generations;
  const MomentChooser choose = [&](const World& world) -> Result<std::vector<Time>> {
    const ScenarioSpec& spec = world.spec();
    report.arena_width = spec.width;
    report.arena_height = spec.height;
    if (spec.sun_positions.empty()) {
      report.has_sun = false;
      return Error{"the scenario has no sun: consensus classes are positions relative to it"};
    }
    if (generations.empty()) {
      generations = DefaultConsensusGenerations(spec.generations, spec.sun_switch_every_generations);
    }
    if (generations.empty()) return Error{"the run has no generation to classify"};
    std::sort(generations.begin(), generations.end());
    generations.erase(std::unique(generations.begin(), generations.end()), generations.end());
    if (generations.back() >= spec.generations) {
      return Error{fmt::format("--generations: {} is past the run's last generation, {}",
                               generations.back(), spec.generations - 1)};
    }
    lifetime = world.lifetime_time();
    stable_time = StepsToTime(static_cast<std::int64_t>(options.thresholds.stable * spec.lifetime));
    std::vector<Time> moments;
    for (std::uint32_t g : generations) {
      const Time end = (Time{g} + 1) * lifetime;
      moments.push_back(end);
      moments.push_back(std::max<Time>(0, end - stable_time));
    }
    return moments;
  };
  std::map<Time, SwarmPoses> poses;  // ordered: keyed by time, iterated in time order
  const SampleCallback sample = [&](Time t, const Simulation& sim) {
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
