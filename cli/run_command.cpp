#include "cli/run_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <ostream>
#include <string>
#include <string_view>

#include "runs/run_to_directory.h"
#include "runs/scenario_files.h"

namespace medea {
namespace {

void PrintGeneration(const RunProgress& progress, const RunCommandOptions& options,
                     std::ostream& out, std::ostream& err) {
  const GenerationRow& row = progress.row;
  if (options.progress) err << "\r\033[K";
  if (!options.quiet) {
    // A mean over no robots is missing (NaN): printed as "-".
    const auto mean = [](double v, int width, int decimals) {
      return std::isnan(v) ? fmt::format("{:>{}}", "-", width)
                           : fmt::format("{:>{}.{}f}", v, width, decimals);
    };
    fmt::print(out, "gen {:>5}  active {:>4}/{}  list {}  sigma {}\n", row.generation,
               row.active_robots, progress.robot_count, mean(row.mean_list_size, 6, 2),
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

// What the columns of the lines per generation are, printed once above them.
void PrintGenerationHeader(const RunCommandOptions& options, std::ostream& out) {
  if (options.quiet) return;
  fmt::print(out, "gen: generation; active: robots carrying a genome / robots; list: mean genomes "
                  "received per active robot; sigma: mean mutation step of the genomes born (-: none)\n");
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

void PrintSummary(const RunSummary& summary, std::ostream& out) {
  // The robot-steps this process simulated: a branch or a resumed run starts past step 0.
  const auto steps = static_cast<std::uint64_t>((summary.end_time - summary.start_time) / kStep);
  const std::uint64_t robot_steps = steps * summary.robot_count;
  const std::string from =
      summary.start_time > 0 ? fmt::format(" from step {}", summary.start_time / kStep) : "";
  fmt::print(out,
             "done: {} generations of {} robots, seed {}: {} robot-steps{} in {:.2f} s "
             "({:.3g} robot-steps/s); {} carry a genome at the end\n",
             summary.generations, summary.robot_count, summary.seed, robot_steps, from,
             summary.seconds, static_cast<double>(robot_steps) / summary.seconds,
             summary.robots_with_genome_at_end);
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

volatile std::sig_atomic_t g_stop_signal = 0;

void NoteStopSignal(int signal) { g_stop_signal = signal; }

// Until the run returns, SIGINT and SIGTERM ask it to stop at its next checkpoint.
class StopOnSignals {
 public:
  StopOnSignals() {
    struct sigaction action {};
    action.sa_handler = NoteStopSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// The end of a run stopped by a signal: the line that says how to resume, then the process
// ends by the same signal, as it would have without the snapshot.
[[noreturn]] void EndBySignal(const RunError& error, std::ostream& err) {
  err << "medea run: " << error.message << "\n";
  err.flush();
  std::signal(error.signal, SIG_DFL);
  std::raise(error.signal);
  std::_Exit(128 + error.signal);
}

// A scenario error about run.generations, named as the user gave it: --generations is passed on
// as the last override, so a run.generations from --set is the flag's value.
std::string InTheFlagsWords(std::string_view error, const RunCommandOptions& options) {
  constexpr std::string_view kSetGenerations = "--set: run.generations: ";
  if (!options.generations || !error.starts_with(kSetGenerations)) return std::string(error);
  return "--generations: " + std::string(error.substr(kSetGenerations.size()));
}

int ReportRun(const RunResult& result, const RunCommandOptions& options, std::ostream& out,
              std::ostream& err) {
  if (options.progress) err << "\r\033[K";
  if (!result.ok()) {
    if (result.error().failure == RunFailure::kStopped) EndBySignal(result.error(), err);
    err << "medea run: " << InTheFlagsWords(result.error().message, options) << "\n";
    return result.error().failure == RunFailure::kBadInput ? 2 : 1;
  }
  PrintSummary(result.summary(), out);
  return 0;
}

// One line per thing noted, each named as the command's messages are.
void PrintNote(const std::string& note, std::ostream& err) {
  for (std::size_t begin = 0, end; begin < note.size(); begin = end + 1) {
    end = note.find('\n', begin);
    if (end == std::string::npos) end = note.size();
    err << "medea run: " << note.substr(begin, end - begin) << "\n";
  }
}

// A run into `dir` that prints its generations and stops on SIGINT or SIGTERM.
RunDirectoryOptions Reporting(const std::string& dir, const RunCommandOptions& options,
                              std::ostream& out, std::ostream& err) {
  RunDirectoryOptions run;
  run.out_dir = dir;
  run.on_generation = [&options, &out, &err](const RunProgress& progress) {
    PrintGeneration(progress, options, out, err);
  };
  run.stop_signal = &g_stop_signal;
  return run;
}

int ResumeCommand(const RunCommandOptions& options, std::ostream& out, std::ostream& err) {
  const RunDirectoryOptions run = Reporting(options.resume_dir, options, out, err);
  std::string note;
  StopOnSignals stop;
  PrintGenerationHeader(options, out);
  const RunResult result = ResumeInDirectory(run, &note);
  PrintNote(note, err);
  return ReportRun(result, options, out, err);
}

int BranchCommand(const RunCommandOptions& options, std::ostream& out, std::ostream& err) {
  BranchSpec branch;
  branch.parent_log = options.branch_from;
  branch.at_generation = options.branch_at;
  branch.overrides = options.overrides;
  if (options.generations) {
    branch.overrides.push_back(fmt::format("run.generations={}", *options.generations));
  }
  const RunDirectoryOptions run = Reporting(options.out_dir, options, out, err);
  std::string note;
  StopOnSignals stop;
  PrintGenerationHeader(options, out);
  const RunResult result = BranchToDirectory(branch, run, &note);
  PrintNote(note, err);
  return ReportRun(result, options, out, err);
}

}  // namespace

int RunCommand(const RunCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.resume_dir.empty()) return ResumeCommand(options, out, err);
  if (!options.branch_from.empty()) return BranchCommand(options, out, err);
  std::vector<std::string> overrides = options.overrides;
  if (options.generations) overrides.push_back(fmt::format("run.generations={}", *options.generations));
  Result<ScenarioSpec> spec = LoadScenarioFile(options.scenario_path, overrides);
  if (!spec) {
    err << "medea run: " << InTheFlagsWords(spec.error(), options) << "\n";
    return 2;
  }
  RunDirectoryOptions run;
  run.out_dir = options.out_dir;
  run.scenario_name = options.scenario_path;
  run.pose_every = options.pose_every;
  run.write_log = options.write_log;
  run.on_generation = [&](const RunProgress& progress) {
    PrintGeneration(progress, options, out, err);
  };
  run.stop_signal = &g_stop_signal;
  StopOnSignals stop;
  PrintGenerationHeader(options, out);
  const RunResult result = RunToDirectory(*spec, options.seed, run);
  return ReportRun(result, options, out, err);
}

}  // namespace medea
