#include "replay/view.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "replay/genealogy_table.h"
#include "replay/genome_clusters.h"
#include "replay/indicators.h"
#include "replay/lineage_branches.h"
#include "replay/phylogeny_export.h"
#include "replay/rerun.h"
#include "replay/view_recording.h"

namespace medea {
namespace {

// Page bytes per robot and frame, base64 included: a generous estimate of positions, heading,
// state and genome together (docs/performance.md, "The replay page", has the measured figure);
// energy adds a byte at most.
constexpr double kBytesPerRobotFrame = 2.0;
constexpr double kEnergyBytesPerRobotFrame = 1.0;
constexpr double kTemplateAllowance = 300'000;
constexpr double kMinimumFrameBudget = 1'000'000;
constexpr int kMaxThinning = 6;  // rebuilds with half the frames before giving up on the budget

struct Window {
  Time start = 0;
  Time end = 0;
};

Result<Window> FrameWindow(const ViewOptions& options, const World& world) {
  // --from G from the start of generation G, --to G to its end, as verify --from and --to.
  const std::uint32_t last = world.spec().generations - 1;
  const std::uint32_t from = options.from_generation.value_or(0);
  const std::uint32_t to = options.to_generation.value_or(last);
  for (const auto& [flag, g] : {std::pair{"--from", from}, std::pair{"--to", to}}) {
    if (g > last) {
      return Error{fmt::format("{} {} is past the run's last generation, {}", flag, g, last)};
    }
  }
  if (from > to) return Error{fmt::format("--from {} is after --to {}", from, to)};
  if (options.every && *options.every == 0) return Error{"--every must be at least 1"};
  const Time lifetime = world.lifetime_time();
  return Window{from * lifetime, std::min((Time{to} + 1) * lifetime, world.end_time())};
}

// Everything the re-run feeds: the page's events, the genealogy and the indicators.
struct Observers {
  explicit Observers(const World& world)
      : indicators(world.lifetime_time(), CoverageCellCount(world.width(), world.height()),
                   [this](const GenerationRow& row) { rows.push_back(row); }),
        events(&both) {
    both.Add(&genealogy);
    both.Add(&indicators);
  }

  GenealogyTableBuilder genealogy;
  std::vector<GenerationRow> rows;
  IndicatorTracker indicators;
  FanOutSink both;
  ViewEventRecorder events;
  LivingGenomes living;  // at each generation end, for the genome clusters
};

// A run that stopped at extinction (run.stop_at_extinction) never ran the steps after it.
bool StoppedBefore(const Simulation& sim, Time t) { return sim.Done() && t > sim.now(); }

// Samples frames at start, start + every steps, ..., and at the end; stops early when the
// re-run stops (a divergence or the log's end), without the frame it could not check.
void RecordFrames(LogRerun& rerun, Observers& observers, Window window, std::uint32_t every,
                  const ViewProgress& progress, ViewFrames* frames) {
  const Time stride = StepsToTime(every);
  const Time run_end = rerun.world().end_time();
  const std::size_t expected = static_cast<std::size_t>((window.end - window.start) / stride) + 2;
  frames->Reserve(expected, rerun.world().spec().robot_count, rerun.world().spec().energy_enabled);
  const Time lifetime = rerun.world().lifetime_time();
  Time next_report = 0;
  for (Time t = window.start;; t = std::min(t + stride, window.end)) {
    // The run's very end is shown after its last events (the final generation's selections).
    const Time limit = t == run_end ? run_end + 1 : t;
    SampleGenerationEnds(rerun, t, &observers.living);
    if (rerun.stopped()) return;
    rerun.RunUntil(limit);
    if (rerun.stopped() || StoppedBefore(rerun.simulation(), t)) return;
    SampleFrame(rerun.simulation(), observers.events, t, frames);
    if (progress && t >= next_report) {
      progress(t, window.end);
      next_report = t + lifetime;
    }
    if (t == window.end) return;
  }
}

std::string TruncationNote(const LogStatus& status, const ViewFrames& frames) {
  const Time last = frames.times.empty() ? 0 : frames.times.back();
  return fmt::format("The log is truncated at byte {} ({}): this page shows the run up to step {}",
                     status.offset, status.message, last / kStep);
}

}  // namespace

std::uint32_t ChooseFrameEvery(std::uint32_t robots, std::int64_t steps, std::uint64_t genomes,
                               std::uint32_t weight_count, bool energy, std::size_t budget_bytes) {
  const double weight_bytes = genomes * weight_count <= 3'000'000 ? 2.0 : 1.0;
  const double genealogy = static_cast<double>(genomes) * (weight_count * weight_bytes + 40.0) * 1.37;
  const double frame_budget = std::max(kMinimumFrameBudget,
                                       static_cast<double>(budget_bytes) - kTemplateAllowance -
                                           genealogy);
  const double per_frame =
      robots * (kBytesPerRobotFrame + (energy ? kEnergyBytesPerRobotFrame : 0.0));
  const double every = std::ceil(per_frame * static_cast<double>(steps + 1) / frame_budget);
  return static_cast<std::uint32_t>(std::clamp(every, 1.0, static_cast<double>(std::max<std::int64_t>(steps, 1))));
}

namespace {

// Builds the page from what the re-run recorded; halves the frames while it exceeds the budget
// (only when `every` was chosen, not given).
Result<Ok> BuildViewPage(const ViewOptions& options, const LogRerun& rerun, Observers& observers,
                         ViewFrames& frames, ViewResult* result) {
  observers.indicators.Finish();
  Result<GenealogyTable> table = observers.genealogy.Finish();
  if (!table) return Error{fmt::format("{}: {}", options.log_path, table.error())};
  const LineageBranches branches = FindLineageBranches(*table);
  PageData data;
  data.header = &rerun.header();
  data.world = &rerun.world();
  data.log_name = options.log_path.substr(options.log_path.find_last_of('/') + 1);
  data.frames = &frames;
  data.events = &observers.events;
  data.genealogy = &*table;
  data.branches = &branches;
  data.newick = ExtantNewick(*table);
  data.indicators = &observers.rows;
  // Fewer than 2 genomes over the run have no components, hence no clusters: the page then
  // colours by state when asked for clusters.
  Result<GenomeClusterTable> clusters =
      ClusterEveryGeneration(observers.living, rerun.world().spec().robot_count);
  if (clusters) data.clusters = &*clusters;
  const FoodField& food = rerun.simulation().food();
  for (FoodId k = 0; k < food.size(); ++k) data.food_positions.push_back(food.position(k));
  if (result->log_status.end == LogEnd::kTruncated) {
    data.truncated = TruncationNote(result->log_status, frames);
  }
  for (int attempt = 0;; ++attempt) {
    data.every = result->every;
    Result<std::string> page = BuildPage(data, ViewerPageTemplate(), &result->size);
    if (!page) return Error{page.error()};
    const bool over = result->size.total > options.budget_bytes;
    if (!over || !result->every_was_chosen || attempt == kMaxThinning || frames.count() < 3) {
      result->page = std::move(page.value());
      result->frames = frames.count();
      return Ok{};
    }
    frames.Thin(2);
    result->every *= 2;
  }
}

}  // namespace

Result<ViewResult> MakeView(const ViewOptions& options, const ViewProgress& progress) {
  Result<std::unique_ptr<LogRerun>> opened = LogRerun::Open(options.log_path, {});
  if (!opened) return Error{opened.error()};
  LogRerun& rerun = **opened;
  if (const LogHeader& header = rerun.header(); header.is_branch()) {
    // The page colours robots by their genomes' births and lineages, which begin in the parent.
    return Error{DescribeBranchLog(options.log_path, header) +
                 ": the page shows a run from its start, and this one's genomes were born in the "
                 "parent; view the parent log, draw the branch's steps with medea frame --colour "
                 "state, or compare the two with medea diff"};
  }
  const World& world = rerun.world();
  const ScenarioSpec& spec = world.spec();
  Result<Window> window = FrameWindow(options, world);
  if (!window) return Error{fmt::format("{}: {}", options.log_path, window.error())};
  Observers observers(world);
  Result<Ok> started = rerun.Start(&observers.events);
  if (!started) return Error{started.error()};

  ViewResult result;
  result.header = rerun.header();
  result.robots = spec.robot_count;
  const std::int64_t steps = (window->end - window->start) / kStep;
  const std::uint64_t genomes_estimate =
      std::uint64_t{spec.robot_count} * (window->end / world.lifetime_time() + 1);
  result.every_was_chosen = !options.every;
  result.every = options.every.value_or(ChooseFrameEvery(
      spec.robot_count, steps, genomes_estimate, world.controller().WeightCount(),
      spec.energy_enabled, options.budget_bytes));

  ViewFrames frames;
  RecordFrames(rerun, observers, *window, result.every, progress, &frames);
  // A complete run's log must end where the re-run does.
  if (window->end == world.end_time() && !rerun.stopped()) rerun.Finish();
  const DivergenceFinder& finder = rerun.finder();
  result.events_matched = finder.events_matched();
  result.log_status = rerun.log_status();
  if (finder.divergence()) {
    result.divergence = finder.divergence();
    return result;
  }
  if (result.log_status.end == LogEnd::kCorrupt) {
    return Error{fmt::format("{}: the log is corrupt at offset {}: {}", options.log_path,
                             result.log_status.offset, result.log_status.message)};
  }
  if (frames.count() == 0 && StoppedBefore(rerun.simulation(), window->start)) {
    return Error{fmt::format("{}: --from {}: the run stopped at extinction at step {}, before it",
                             options.log_path, options.from_generation.value_or(0),
                             rerun.simulation().now() / kStep)};
  }
  if (frames.count() == 0) {
    return Error{fmt::format("{}: the log ends before the first frame of the view",
                             options.log_path)};
  }
  Result<Ok> built = BuildViewPage(options, rerun, observers, frames, &result);
  if (!built) return Error{built.error()};
  return result;
}

}  // namespace medea
