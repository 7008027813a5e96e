// `medea run`: loads a scenario file with its overrides, runs it into a directory
// (runs/run_to_directory.h: indicators.csv, outcome.csv, scenario.toml and the event log
// run.mlog), and prints a line per generation, a progress line and a summary.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace medea {

struct RunCommandOptions {
  std::string scenario_path;
  std::string resume_dir;  // --resume DIR: go on with the stopped run in DIR instead
  std::string branch_from;  // --from LOG: a what-if branch of LOG at generation branch_at
  std::uint32_t branch_at = 0;
  std::uint64_t seed = 1;
  std::string out_dir = "out";
  std::vector<std::string> overrides;        // --set key=value
  std::optional<std::uint32_t> generations;  // --generations G
  std::uint32_t pose_every = 0;
  bool write_log = true;  // run.mlog in out_dir (--no-log turns it off)
  bool quiet = false;     // no line per generation (nor their header)
  bool progress = false;  // status line with time left (on when stderr is a terminal, unless
                          // --no-progress; --quiet keeps it)
};

// Returns the process exit code: 0 on success, 2 on bad input, 1 on a failure while running.
// On SIGINT or SIGTERM the run stops at its next checkpoint, after a snapshot, says how to
// resume, and ends the process by that signal (exit status 130 or 143 in a shell).
int RunCommand(const RunCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
