#include "replay/frame_svg.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "replay/consensus.h"
#include "replay/genealogy_table.h"
#include "replay/genome_clusters.h"
#include "replay/lineage_branches.h"
#include "replay/rerun.h"
#include "replay/view_palette.h"
#include "replay/view_recording.h"

namespace medea {

std::optional<FrameColour> ParseFrameColour(std::string_view name) {
  if (name == "state") return FrameColour::kState;
  if (name == "lineage") return FrameColour::kLineage;
  if (name == "sigma") return FrameColour::kSigma;
  if (name == "energy") return FrameColour::kEnergy;
  if (name == "region") return FrameColour::kRegion;
  if (name == "cluster") return FrameColour::kCluster;
  return std::nullopt;
}

namespace {

// The moment a still shows, as sampled from the re-run.
struct Still {
  ViewFrames frame;                  // one frame
  std::vector<Vec2> food;            // by item
  std::vector<bool> food_present;    // by item
  std::size_t sun = 0;               // index of the sun's position
  std::vector<std::int32_t> branch;  // by births row (lineage colours only)
  std::vector<std::uint8_t> cluster;  // by robot, 0 for none (cluster colours only)
  std::uint32_t cluster_generation = 0;
  std::vector<std::uint32_t> cluster_sizes;  // of that generation's clusters
};

// The page's region colours (viewer/colours.js): the ramp's bright end toward the sun.
std::string RegionColour(const Still& still, const ScenarioSpec& spec, RobotId r) {
  if (still.frame.state[r] != static_cast<std::uint8_t>(ViewState::kActive)) {
    return std::string(palette::kNoBranch);
  }
  SwarmPoses arena;
  arena.width = spec.width;
  arena.height = spec.height;
  arena.sun = spec.sun_positions[still.sun];
  const Vec2 at{still.frame.x[r], still.frame.y[r]};
  switch (RegionAt(Length(at - arena.sun), SunReach(arena), ConsensusThresholds{})) {
    case SunRegion::kToward: return palette::RampColour(1.0).data();
    case SunRegion::kMiddle: return palette::RampColour(0.5).data();
    case SunRegion::kAway: return palette::RampColour(0.0).data();
  }
  return std::string(palette::kNoBranch);
}

std::string ClusterColour(std::uint8_t cluster) {
  if (cluster == 0) return std::string(palette::kNoBranch);
  return std::string(palette::kBranches[(cluster - 1) % palette::kBranches.size()]);
}

std::string RobotColour(const Still& still, const ViewEventRecorder& events, FrameColour colour,
                        const ScenarioSpec& spec, RobotId r) {
  const std::int32_t row = still.frame.genome[r];
  switch (colour) {
    case FrameColour::kState: break;
    case FrameColour::kLineage:
      if (row < 0) break;
      if (still.branch[row] < 0) return std::string(palette::kNoBranch);
      return std::string(palette::kBranches[still.branch[row] % palette::kBranches.size()]);
    case FrameColour::kSigma:
      if (row < 0) break;
      return palette::RampColour(palette::SigmaRampPosition(events.births[row].sigma,
                                                            spec.sigma_min, spec.sigma_max))
          .data();
    case FrameColour::kEnergy:
      return palette::RampColour(still.frame.energy[r] / spec.energy_max).data();
    case FrameColour::kRegion: return RegionColour(still, spec, r);
    case FrameColour::kCluster: return ClusterColour(still.cluster[r]);
  }
  return std::string(palette::kState[still.frame.state[r]]);
}

void WriteArena(const Still& still, const ScenarioSpec& spec, std::string* svg) {
  auto it = std::back_inserter(*svg);
  fmt::format_to(it,
                 "<rect class=\"arena\" x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"{}\" "
                 "stroke=\"{}\" stroke-width=\"2\"/>\n",
                 spec.width, spec.height, palette::kBackground, palette::kWall);
  for (const ObstacleSegment& o : spec.obstacles) {
    fmt::format_to(it,
                   "<line class=\"obstacle\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" "
                   "stroke-width=\"{}\" stroke-linecap=\"round\"/>\n",
                   o.a.x, o.a.y, o.b.x, o.b.y, palette::kObstacle, o.thickness);
  }
  for (std::size_t k = 0; k < still.food.size(); ++k) {
    fmt::format_to(it, "<circle class=\"food\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>\n",
                   still.food[k].x, still.food[k].y, spec.food_radius,
                   still.food_present[k] ? palette::kFood : palette::kFoodAway);
  }
  if (!spec.sun_positions.empty()) {
    const Vec2 sun = spec.sun_positions[still.sun];
    fmt::format_to(it, "<circle class=\"sun\" cx=\"{}\" cy=\"{}\" r=\"10\" fill=\"{}\"/>\n", sun.x,
                   sun.y, palette::kSun);
  }
}

void WriteRobots(const Still& still, const ViewEventRecorder& events, FrameColour colour,
                 const ScenarioSpec& spec, std::string* svg) {
  auto it = std::back_inserter(*svg);
  const double r = spec.robot_radius;
  for (RobotId id = 0; id < still.frame.robots; ++id) {
    const double x = still.frame.x[id];
    const double y = still.frame.y[id];
    const double h = still.frame.heading[id];
    // Display only: std::cos/sin are fine off the trajectory path.
    fmt::format_to(it,
                   "<g class=\"robot\" data-robot=\"{}\"><circle cx=\"{:.3f}\" cy=\"{:.3f}\" "
                   "r=\"{}\" fill=\"{}\" stroke=\"#1d1d1d\" stroke-width=\"{:.3f}\"/>"
                   "<line x1=\"{:.3f}\" y1=\"{:.3f}\" x2=\"{:.3f}\" y2=\"{:.3f}\" "
                   "stroke=\"#1d1d1d\" stroke-width=\"{:.3f}\"/></g>\n",
                   id, x, y, r, RobotColour(still, events, colour, spec, id), r * 0.2, x, y,
                   x + r * std::cos(h), y + r * std::sin(h), r * 0.25);
  }
}

// A coloured dot before a label in the text's own colour (a pale colour stays readable).
std::string Swatch(std::string_view colour, const std::string& label) {
  return fmt::format("<tspan fill=\"{}\">&#9679;</tspan> {} ", colour, label);
}

std::string LegendText(const Still& still, FrameColour colour) {
  switch (colour) {
    case FrameColour::kState: {
      std::string text;
      for (std::size_t s = 0; s < palette::kState.size(); ++s) {
        text += fmt::format("<tspan fill=\"{}\">&#9679; {}</tspan> ", palette::kState[s],
                            palette::kStateNames[s]);
      }
      return text;
    }
    case FrameColour::kLineage: return "colour: branch of the final population's tree";
    case FrameColour::kSigma: return "colour: sigma, log scale from sigma_min (dark) to sigma_max";
    case FrameColour::kEnergy: return "colour: energy, from 0 (dark) to the maximum";
    case FrameColour::kRegion: {
      const ConsensusThresholds t;
      const std::string toward = fmt::format("toward the sun (within {})", t.near);
      const std::string away = fmt::format("away (beyond {} of its reach)", t.far);
      return Swatch(palette::RampColour(1.0).data(), toward) +
             Swatch(palette::RampColour(0.5).data(), "between") +
             Swatch(palette::RampColour(0.0).data(), away) + Swatch(palette::kNoBranch, "inactive");
    }
    case FrameColour::kCluster: {
      std::string text =
          fmt::format("genome clusters of generation {}: ", still.cluster_generation);
      for (std::size_t c = 0; c < still.cluster_sizes.size(); ++c) {
        text += Swatch(ClusterColour(static_cast<std::uint8_t>(c + 1)),
                       fmt::format("{} ({})", c + 1, still.cluster_sizes[c]));
      }
      return text + Swatch(palette::kNoBranch, "not clustered");
    }
  }
  return "";
}

std::string WriteSvg(const Still& still, const ViewEventRecorder& events, FrameColour colour,
                     const ScenarioSpec& spec, std::int64_t step, std::uint64_t seed) {
  const double legend = 18.0;
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"-2 -2 {} {}\" width=\"{}\" "
      "height=\"{}\" font-family=\"sans-serif\" font-size=\"11\">\n"
      "<title>{}, seed {}, step {}</title>\n",
      spec.width + 4, spec.height + 4 + legend, spec.width + 4, spec.height + 4 + legend,
      spec.name, seed, step);
  WriteArena(still, spec, &svg);
  WriteRobots(still, events, colour, spec, &svg);
  svg += fmt::format("<text class=\"legend\" x=\"2\" y=\"{}\">{}, seed {}, step {} &#183; {}</text>\n",
                     spec.height + legend - 2, spec.name, seed, step, LegendText(still, colour));
  svg += "</svg>\n";
  return svg;
}

// Runs to the moment and samples it; false if the re-run stopped before it (a divergence, the
// log's end, or extinction). The run's last step is shown after its last events.
bool RunToStill(LogRerun& rerun, const ViewEventRecorder& events, std::int64_t step,
                        Still* still) {
  const World& world = rerun.world();
  const Time t = StepsToTime(step);
  rerun.RunUntil(t == world.end_time() ? t + 1 : t);
  if (rerun.stopped()) return false;
  const Simulation& sim = rerun.simulation();
  if (sim.Done() && t > sim.now()) return false;  // stopped at extinction before the step
  SampleFrame(sim, events, t, &still->frame);
  for (FoodId k = 0; k < sim.food().size(); ++k) {
    still->food.push_back(sim.food().position(k));
    still->food_present.push_back(sim.energy_phase() && sim.food().available(k));
  }
  still->sun = sim.sun_index();
  return true;
}

// Each robot's genome cluster in the generation of the step (the last one at the run's end), as
// the page looks it up.
Result<Ok> FindClusters(const LivingGenomes& living, const ViewEventRecorder& events,
                        const World& world, std::int64_t step, Still* still) {
  Result<GenomeClusterTable> table = ClusterEveryGeneration(living, still->frame.robots);
  if (!table) return Error{table.error()};
  const auto at = static_cast<std::size_t>(StepsToTime(step) / world.lifetime_time());
  const auto g = static_cast<std::uint32_t>(std::min(at, table->generations() - 1));
  still->cluster_generation = g;
  still->cluster_sizes.assign(table->k[g], 0);
  for (RobotId r = 0; r < still->frame.robots; ++r) {
    const std::int32_t row = still->frame.genome[r];
    const GenomeId carried = row < 0 ? kNoGenome : events.births[row].id;
    const std::uint8_t c = row < 0 ? 0 : table->ClusterOf(g, r, carried);
    still->cluster.push_back(c);
  }
  for (RobotId r = 0; r < still->frame.robots; ++r) {
    const std::uint8_t c = table->cluster[std::size_t{g} * table->robots + r];
    if (c > 0) ++still->cluster_sizes[c - 1];
  }
  return Ok{};
}

// A branch's log starts at its branch point, and its robots carry genomes born in the parent:
// it has no steps before that point, and no births to colour by lineage, sigma or cluster.
Result<Ok> CheckBranchFrame(const LogHeader& header, const FrameOptions& options) {
  if (!header.is_branch()) return Ok{};
  const std::string branch = DescribeBranchLog(options.log_path, header);
  if (options.at_step >= 0 && options.at_step < header.branch_time / kStep) {
    return Error{fmt::format("{}: --at {} comes before it; draw that step from the parent log",
                             branch, options.at_step)};
  }
  const FrameColour c = options.colour;
  if (c == FrameColour::kLineage || c == FrameColour::kSigma || c == FrameColour::kCluster) {
    return Error{fmt::format("{}, and its genomes were born in the parent: --colour lineage, "
                             "sigma and cluster need their births; use state, energy or region, "
                             "or draw the parent log", branch)};
  }
  return Ok{};
}

}  // namespace

Result<FrameResult> MakeFrameSvg(const FrameOptions& options) {
  Result<std::unique_ptr<LogRerun>> opened = LogRerun::Open(options.log_path, {});
  if (!opened) return Error{opened.error()};
  LogRerun& rerun = **opened;
  const ScenarioSpec& spec = rerun.world().spec();
  if (Result<Ok> fits = CheckBranchFrame(rerun.header(), options); !fits) {
    return Error{fits.error()};
  }
  const std::int64_t first_step = rerun.header().branch_time / kStep;
  const std::int64_t last_step = rerun.world().end_time() / kStep;
  if (options.at_step < first_step || options.at_step > last_step) {
    return Error{fmt::format("{}: --at {} is outside the run (steps {} to {})", options.log_path,
                             options.at_step, first_step, last_step)};
  }
  if (options.colour == FrameColour::kEnergy && !spec.energy_enabled) {
    return Error{fmt::format("{}: --colour energy: scenario {} has no energy", options.log_path,
                             spec.name)};
  }
  if (options.colour == FrameColour::kRegion && spec.sun_positions.empty()) {
    return Error{fmt::format("{}: --colour region: scenario {} has no sun", options.log_path,
                             spec.name)};
  }
  GenealogyTableBuilder genealogy;
  ViewEventRecorder events(&genealogy);
  Result<Ok> started = rerun.Start(&events);
  if (!started) return Error{started.error()};

  Still still;
  const bool clusters = options.colour == FrameColour::kCluster;
  LivingGenomes living;
  if (clusters) SampleGenerationEnds(rerun, StepsToTime(options.at_step), &living);
  const bool sampled = !rerun.stopped() && RunToStill(rerun, events, options.at_step, &still);
  // Lineage colours need the final population, cluster colours every generation: run on to the
  // end.
  if (sampled && (options.colour == FrameColour::kLineage || clusters)) {
    if (clusters) SampleGenerationEnds(rerun, rerun.world().end_time(), &living);
    if (!rerun.stopped()) rerun.RunUntil(rerun.world().end_time() + 1);
    rerun.Finish();
  }
  FrameResult result;
  result.robots = spec.robot_count;
  if (rerun.finder().divergence()) {
    result.divergence = rerun.finder().divergence();
    return result;
  }
  const LogStatus& status = rerun.log_status();
  if (status.end == LogEnd::kCorrupt) {
    return Error{fmt::format("{}: the log is corrupt at offset {}: {}", options.log_path,
                             status.offset, status.message)};
  }
  const Simulation& sim = rerun.simulation();
  if (!sampled && sim.Done() && StepsToTime(options.at_step) > sim.now()) {
    return Error{fmt::format("{}: --at {} is after the run's end: it stopped at extinction at "
                             "step {}", options.log_path, options.at_step, sim.now() / kStep)};
  }
  if (!sampled) {
    return Error{fmt::format("{}: --at {} is past the end of the truncated log ({})",
                             options.log_path, options.at_step, status.message)};
  }
  if (options.colour == FrameColour::kLineage) {
    Result<GenealogyTable> table = genealogy.Finish();
    if (!table) return Error{fmt::format("{}: {}", options.log_path, table.error())};
    still.branch = FindLineageBranches(*table).branch;
  }
  if (clusters) {
    Result<Ok> found = FindClusters(living, events, rerun.world(), options.at_step, &still);
    if (!found) {
      return Error{fmt::format("{}: --colour cluster: {}", options.log_path, found.error())};
    }
  }
  result.svg = WriteSvg(still, events, options.colour, spec, options.at_step, rerun.header().seed);
  return result;
}

}  // namespace medea
