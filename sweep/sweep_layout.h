// The output directory of a sweep (docs/sweeps.md):
//
//   OUT/sweep.toml            a copy of the sweep file (a resumed sweep must match it)
//   OUT/points.csv            run,point,<axis keys...>,seed,dir: every run, in index order
//   OUT/runs/<point>-<k=v,...>/seed-<n>/
//        run.mlog, indicators.csv, outcome.csv, scenario.toml   what `medea run` writes
//                                  (runs/run_directory.h)
//        stdout.log, stderr.log    the run's output
//        started                   "HOST PID" of the run's process, written when it starts
//        exit                      "exit N" or "signal N", written when it ends
//   OUT/slurm/                     the batch script, the job id and the tasks' output
//
// A run of a sweep is complete only when its process exited 0 (its `exit` marker says so), its
// files are complete as runs/run_directory.h says (RunIsComplete: run.mlog ends with its trailer
// and outcome.csv is there), and its log's header matches the run (SweepRunIncomplete). A run
// killed by a signal once its files were written is not complete. Anything else in its directory
// is re-run from scratch.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/result.h"
#include "runs/run_directory.h"
#include "sweep/sweep_file.h"

namespace medea {

inline constexpr const char* kSweepCopyName = "sweep.toml";
inline constexpr const char* kPointsName = "points.csv";
inline constexpr const char* kRunStdoutName = "stdout.log";
inline constexpr const char* kRunStderrName = "stderr.log";
inline constexpr const char* kRunStartedName = "started";
inline constexpr const char* kRunExitName = "exit";

// True if the run's log was written by this engine version for this run's scenario (the base
// scenario with the point's overrides, canonical text hash) and seed. A complete run that does
// not match (the base scenario or medea changed since) must be run again, not merged.
struct SweepSpec;
struct SweepRun;
bool RunMatches(const SweepSpec& spec, const SweepRun& run, const std::string& run_dir);

// Why the run in `run_dir` is not complete, or "" if it is: its `exit` marker must say "exit 0",
// RunIsComplete must hold, and its log's header must be this medea's, for `seed`, and for the
// scenario.toml the run wrote beside it.
std::string SweepRunIncomplete(const std::string& run_dir, std::uint64_t seed);

// Whether an incomplete run in `run_dir` can go on with `medea run --resume` rather than start
// again: its log is of this run as RunMatches says, has no trailer, holds at least one snapshot,
// and the scenario.toml beside it is the one its log was run from.
bool RunResumable(const SweepSpec& spec, const SweepRun& run, const std::string& run_dir);

// Creates OUT, writes points.csv and the copy of the sweep file. Fails if OUT holds the copy of
// a different sweep file (a resumed sweep must be the same sweep).
Result<Ok> PrepareSweepDir(const SweepSpec& spec, const std::vector<SweepRun>& runs);

// Holds an exclusive lock on OUT/sweep.lock (flock) while it lives, so that two local sweeps
// cannot run into one directory at once (SLURM tasks share the directory and do not lock it).
class SweepDirLock {
 public:
  // Fails if another process holds the lock.
  static Result<std::unique_ptr<SweepDirLock>> Acquire(const std::string& out_dir);
  ~SweepDirLock();
  SweepDirLock(const SweepDirLock&) = delete;
  SweepDirLock& operator=(const SweepDirLock&) = delete;

 private:
  explicit SweepDirLock(int fd) : fd_(fd) {}
  int fd_;
};

// The last non-empty line of a file ("" if none or unreadable).
std::string LastLine(const std::string& path);

// This host's name (for the `started` marker).
std::string HostName();

}  // namespace medea
