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
  std::uint64_t seed = 1;
  std::string out_dir = "out";
  std::vector<std::string> overrides;        // --set key=value
  std::optional<std::uint32_t> generations;  // --generations G
  std::uint32_t pose_every = 0;
  bool write_log = true;  // run.mlog in out_dir (--no-log turns it off)
  bool quiet = false;
  bool progress = false;  // status line with time left (on when stderr is a terminal)
};

// Returns the process exit code: 0 on success, 2 on bad input, 1 on a failure while running.
int RunCommand(const RunCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
