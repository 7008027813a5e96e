// Running one scenario with one seed into a directory (runs/run_directory.h): what `medea run`
// does, and so what every run of a sweep does, without the printing. The caller sees each
// generation as it completes through a callback, and gets a summary at the end.
//
// The scenario is checked once, by compiling its world and creating its simulation, before
// anything is written: a bad scenario leaves no directory and no file. The log's header holds
// everything `medea verify` needs to re-run it: the scenario as canonical text, the seed and the
// sampling of poses.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "replay/indicators.h"
#include "scenario/scenario_spec.h"

namespace medea {

// A generation just written to indicators.csv.
struct RunProgress {
  const GenerationRow& row;
  std::uint32_t generations = 0;  // the scenario's run.generations
  double elapsed_seconds = 0.0;   // since the simulation started
};

struct RunDirectoryOptions {
  std::string out_dir;
  std::string scenario_name;    // names the scenario in its errors, e.g. its file
  std::uint32_t pose_every = 0;  // record robot poses every K steps (0: off)
  bool write_log = true;         // run.mlog (without it, a run.mlog left there is removed)
  std::function<void(const RunProgress&)> on_generation;  // may be empty
};

struct RunSummary {
  std::uint32_t generations = 0;       // rows written to indicators.csv
  std::uint32_t robot_count = 0;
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
enum class RunFailure { kBadInput, kWriteFailed };

struct RunError {
  RunFailure failure = RunFailure::kBadInput;
  std::string message;  // a scenario error is prefixed with options.scenario_name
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

}  // namespace medea
