// Runs a sweep's runs on this machine, each as a `medea run` child process of `program` (the
// medea executable itself), so that a run that crashes cannot take the sweep down.
//
// Complete runs are skipped; an incomplete run directory is emptied and the run started again.
// A run that fails is reported (its point, the last line of its stderr and the stderr file's
// path) and the others go on; the result counts it. SIGINT and SIGTERM stop the children
// (SIGTERM, then SIGKILL after a grace period) and the sweep returns; if the sweep process itself
// is killed, the children get SIGKILL from the kernel (PR_SET_PDEATHSIG), so no orphan goes on
// writing into a directory that a resumed sweep re-runs.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "sweep/sweep_file.h"

namespace medea {

struct SweepRunnerOptions {
  std::string program;       // path of the medea executable
  unsigned jobs = 1;         // runs at a time
  std::uint64_t task = 0;    // run the runs with index % tasks == task
  std::uint64_t tasks = 1;
  bool terminal = false;     // a status line redrawn in place; else a plain line now and then
  double report_every_seconds = 10.0;  // plain lines
};

struct SweepRunnerResult {
  std::uint64_t selected = 0;  // runs in this slice
  std::uint64_t skipped = 0;   // complete already
  std::uint64_t done = 0;      // completed now
  std::uint64_t failed = 0;
  bool interrupted = false;    // stopped by a signal
};

// REQUIRES: PrepareSweepDir succeeded for spec.
SweepRunnerResult RunSweepLocally(const SweepSpec& spec, const std::vector<SweepRun>& runs,
                                  const SweepRunnerOptions& options, std::ostream& out,
                                  std::ostream& err);

// The path of the running executable (/proc/self/exe).
std::string SelfExecutable();

}  // namespace medea
