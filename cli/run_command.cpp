#include "cli/run_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <ostream>

#include "runs/run_to_directory.h"
#include "runs/scenario_files.h"

namespace medea {
namespace {

void PrintGeneration(const RunProgress& progress, const RunCommandOptions& options,
                     std::uint32_t robot_count, std::ostream& out, std::ostream& err) {
  const GenerationRow& row = progress.row;
  if (options.progress) err << "\r\033[K";
  if (!options.quiet) {
    // A mean over no robots is missing (NaN): printed as "-".
    const auto mean = [](double v, int width, int decimals) {
      return std::isnan(v) ? fmt::format("{:>{}}", "-", width)
                           : fmt::format("{:>{}.{}f}", v, width, decimals);
    };
    fmt::print(out, "gen {:>5}  active {:>4}/{}  list {}  sigma {}\n", row.generation,
               row.active_robots, robot_count, mean(row.mean_list_size, 6, 2),
               mean(row.mean_sigma, 6, 4));
    out.flush();
  }
  if (options.progress) {
    const double elapsed = progress.elapsed_seconds;
    const double done = static_cast<double>(row.generation + 1) / progress.generations;
    fmt::print(err, "[{}/{} {:3.0f}%] {:.1f} s elapsed, about {:.0f} s left", row.generation + 1,
               progress.generations, 100 * done, elapsed, elapsed / done - elapsed);
    err.flush();
  }
}

std::string OutcomeSentence(const RunSummary& summary) {
  if (!summary.extinction_time) {
    return fmt::format("survived, {} robots carry a genome at the end ({} active in the last "
                       "generation)", summary.robots_with_genome_at_end,
                       summary.last_generation_active);
  }
  return fmt::format("extinct at step {} (generation {})", *summary.extinction_time / kStep,
                     *summary.extinction_generation);
}

void PrintSummary(const RunSummary& summary, std::uint64_t seed, std::ostream& out) {
  const double robot_steps = static_cast<double>(summary.end_time) / kStep * summary.robot_count;
  fmt::print(out,
             "done: {} generations of {} robots, seed {}: {:.3g} robot-steps in {:.2f} s "
             "({:.3g} robot-steps/s); {} carry a genome at the end\n",
             summary.generations, summary.robot_count, seed, robot_steps, summary.seconds,
             robot_steps / summary.seconds, summary.robots_with_genome_at_end);
  fmt::print(out, "outcome: {}\n", OutcomeSentence(summary));
  if (!summary.log_path.empty()) {
    fmt::print(out, "wrote {}, {}, {} and {} ({} events, {} bytes)\n", summary.indicators_path,
               summary.scenario_path, summary.outcome_path, summary.log_path, summary.log_events,
               summary.log_bytes);
  } else {
    fmt::print(out, "wrote {}, {} and {}\n", summary.indicators_path, summary.scenario_path,
               summary.outcome_path);
  }
}

}  // namespace

int RunCommand(const RunCommandOptions& options, std::ostream& out, std::ostream& err) {
  std::vector<std::string> overrides = options.overrides;
  if (options.generations) overrides.push_back(fmt::format("run.generations={}", *options.generations));
  Result<ScenarioSpec> spec = LoadScenarioFile(options.scenario_path, overrides);
  if (!spec) {
    err << "medea run: " << spec.error() << "\n";
    return 2;
  }
  RunDirectoryOptions run;
  run.out_dir = options.out_dir;
  run.scenario_name = options.scenario_path;
  run.pose_every = options.pose_every;
  run.write_log = options.write_log;
  run.on_generation = [&](const RunProgress& progress) {
    PrintGeneration(progress, options, spec->robot_count, out, err);
  };
  const RunResult result = RunToDirectory(*spec, options.seed, run);
  if (options.progress) err << "\r\033[K";
  if (!result.ok()) {
    err << "medea run: " << result.error().message << "\n";
    return result.error().failure == RunFailure::kBadInput ? 2 : 1;
  }
  PrintSummary(result.summary(), options.seed, out);
  return 0;
}

}  // namespace medea
