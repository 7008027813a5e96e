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

RunStatus StatusOfRun(const std::string& run_dir, bool queue_active);

// Prints the counts, then each failed run. Returns 0 if every run is done, 1 if not, 2 if DIR
// is not a sweep directory.
int SweepStatusCommand(const std::string& sweep_dir, std::ostream& out, std::ostream& err);

}  // namespace medea
