// `medea sweep status DIR`: what a sweep's output directory holds, from its points.csv and the
// markers each run directory gets (sweep/sweep_layout.h), plus the queue if the sweep was
// submitted to SLURM and squeue is there.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "common/result.h"

namespace medea {

// One row of points.csv.
struct PointsRow {
  std::uint64_t run = 0;
  std::uint64_t point = 0;
  std::vector<std::string> values;  // one per parameter
  std::uint64_t seed = 0;
  std::string dir;                  // relative to the sweep directory
};

struct PointsTable {
  std::vector<std::string> parameters;  // the axis keys, in order
  std::vector<PointsRow> rows;          // in run order
};

// Reads DIR/points.csv.
Result<PointsTable> ReadPointsTable(const std::string& sweep_dir);

enum class RunState { kDone, kRunning, kFailed, kMissing };

struct RunStatus {
  RunState state = RunState::kMissing;
  std::string detail;  // failed: "exit 2: <last stderr line>"; running: "on HOST"
};

// Done when the run is complete (SweepRunIncomplete); failed when its process ended otherwise;
// running when its process runs: on this host, a process that is not a zombie and runs this run
// (its command line names the run's directory); elsewhere, while the SLURM job is queued.
RunStatus StatusOfRun(const std::string& run_dir, std::uint64_t seed, bool queue_active);

// True if process `pid` of this host is running the run in `run_dir`. kill(pid, 0) is not
// enough: it succeeds on a zombie (a run that died but was not yet reaped) and on a process that
// took the pid of a run that ended.
bool RunProcessRuns(long pid, const std::string& run_dir);

// Prints the counts, then each failed run. Returns 0 if every run is done, 1 if not, 2 if DIR
// is not a sweep directory.
int SweepStatusCommand(const std::string& sweep_dir, std::ostream& out, std::ostream& err);

}  // namespace medea
