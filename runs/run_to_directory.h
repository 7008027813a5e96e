// Running one scenario with one seed into a directory (runs/run_directory.h): what `medea run`
// does, and so what every run of a sweep does, without the printing. The caller sees each
// generation as it completes through a callback, and gets a summary at the end.
//
// The scenario is checked once, by compiling its world and creating its simulation, before
// anything is written: a bad scenario leaves no directory and no file. The log's header holds
// everything `medea verify` needs to re-run it: the scenario as canonical text, the seed and the
// sampling of poses.
#pragma once

#include <csignal>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "replay/indicators.h"
#include "scenario/scenario_spec.h"

namespace medea {

// A generation just written to indicators.csv.
struct RunProgress {
  const GenerationRow& row;
  std::uint32_t generations = 0;  // the scenario's run.generations
  std::uint32_t robot_count = 0;
  double elapsed_seconds = 0.0;   // since the simulation started
};

struct RunDirectoryOptions {
  std::string out_dir;
  std::string scenario_name;    // names the scenario in its errors, e.g. its file
  std::uint32_t pose_every = 0;  // record robot poses every K steps (0: off)
  bool write_log = true;         // run.mlog (without it, a run.mlog left there is removed)
  std::function<void(const RunProgress&)> on_generation;  // may be empty
  // When set, read after every checkpoint: once it holds a signal number, the run writes a
  // snapshot and stops (RunFailure::kStopped), to be resumed by ResumeInDirectory.
  const volatile std::sig_atomic_t* stop_signal = nullptr;
  // What the message of a run stopped that way says to do next; empty: resume it with
  // `medea run --resume DIR`.
  std::string after_stop;
};

struct RunSummary {
  std::uint32_t generations = 0;       // rows written to indicators.csv
  std::uint32_t robot_count = 0;
  std::uint64_t seed = 0;
  Time start_time = 0;  // where this process took the run up: a branch point, a snapshot, or 0
  Time end_time = 0;
  // Robots carrying a genome after the last selections (those that would run a next generation);
  // not the last indicators row's active_robots, the robots that lived through the last
  // generation carrying a genome (README.md, "outcome.csv").
  std::uint32_t robots_with_genome_at_end = 0;
  std::uint32_t last_generation_active = 0;  // the last indicators row's active_robots
  std::optional<Time> extinction_time;         // none: the swarm survived
  std::optional<Time> extinction_generation;
  double seconds = 0.0;                // running the simulation, wall clock
  std::uint64_t log_events = 0;        // 0 without a log
  std::uint64_t log_bytes = 0;
  // The files written, in the order `medea run` names them; log_path is empty without a log.
  std::string indicators_path;
  std::string scenario_path;
  std::string outcome_path;
  std::string log_path;
};

// Why a run did not complete: its input (the scenario, the output directory; `medea run` exits
// 2), or a file that could not be written while it ran (exit 1).
// Or a stop on a signal (options.stop_signal), after a snapshot: `medea run` exits 128 + signal.
enum class RunFailure { kBadInput, kWriteFailed, kStopped };

struct RunError {
  RunFailure failure = RunFailure::kBadInput;
  std::string message;  // a scenario error is prefixed with options.scenario_name
  int signal = 0;       // kStopped: the signal
};

// The summary of a completed run, or why it did not complete.
class [[nodiscard]] RunResult {
 public:
  RunResult(RunSummary summary) : summary_(std::move(summary)) {}  // NOLINT: implicit on purpose
  RunResult(RunError error) : error_(std::move(error)) {}          // NOLINT

  bool ok() const { return summary_.has_value(); }
  const RunSummary& summary() const { return *summary_; }  // REQUIRES: ok()
  const RunError& error() const { return error_; }         // REQUIRES: !ok()

 private:
  std::optional<RunSummary> summary_;
  RunError error_;
};

RunResult RunToDirectory(const ScenarioSpec& spec, std::uint64_t seed,
                         const RunDirectoryOptions& options);

// Goes on with the run in options.out_dir from the last good snapshot of its log: the log is cut
// there, indicators.csv is written again from the log's events before it, and the run goes on
// to its end, giving the files an uninterrupted run gives, byte for byte. options.scenario_name
// and pose_every are ignored (the log's header has them). Refused (kBadInput): a complete run,
// a log without a snapshot, a log of another engine version, a scenario.toml that is not the
// log's. *note (if not null) says what was done, e.g. that a damaged snapshot was passed over.
RunResult ResumeInDirectory(const RunDirectoryOptions& options, std::string* note);

// A what-if branch (`medea run --from LOG --at G --set ...`).
struct BranchSpec {
  std::string parent_log;
  std::uint32_t at_generation = 0;
  std::vector<std::string> overrides;  // "dotted.key=value", applied to the parent's scenario
};

// Goes on from the parent log's last snapshot at or before generation at_generation (a damaged
// one is passed over, noted in *note), under the parent's scenario with the overrides, into
// options.out_dir: a log whose header names the parent (its LogFileHash) and the branch point
// and whose first frame is the snapshot there, indicators.csv with the parent's rows before the
// branch point then the branch's, scenario.toml and outcome.csv. Without overrides its events
// are the parent's after the branch point. Refused (kBadInput): no snapshot at or before the
// generation, a parent that is itself a branch, overrides that change what sizes the state
// (the robots, the food items, the controller, the arena), a run that would end before the
// branch point, an out_dir holding the parent log. options.scenario_name and pose_every are
// ignored (the parent's header has them).
RunResult BranchToDirectory(const BranchSpec& branch, const RunDirectoryOptions& options,
                            std::string* note);

}  // namespace medea
