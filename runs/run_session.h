// What a new run (run_to_directory.cpp) and a resumed one (resume_run.cpp) share: the files a run
// keeps open, the simulation loop that writes snapshots and stops on a signal, and the last
// steps of a complete run. Internal to runs/.
#pragma once

#include <chrono>
#include <fstream>
#include <memory>
#include <string>

#include "engine/simulation.h"
#include "events/log_reader.h"
#include "events/log_writer.h"
#include "replay/indicators.h"
#include "runs/run_to_directory.h"

namespace medea {

using Clock = std::chrono::steady_clock;

// The files a run writes as it goes: the log (if any) and indicators.csv.
struct OpenOutputs {
  std::unique_ptr<LogWriter> log;
  std::ofstream indicators;
};

// The summary's paths of the files in options.out_dir.
RunSummary SummaryWithPaths(const RunDirectoryOptions& options);

// The tracker that writes each indicators row to outputs.indicators as its generation completes,
// counts it in *summary and reports it to options.on_generation.
std::unique_ptr<IndicatorTracker> RowWriter(const Simulation& sim, OpenOutputs& outputs,
                                            const RunDirectoryOptions& options,
                                            RunSummary* summary, Clock::time_point start);

// True if the checkpoint at t is one a snapshot follows (the scenario's run.snapshot_every): the
// first checkpoint at or after each multiple of that many generations. (Simulate writes none
// once the swarm is extinct.)
bool IsSnapshotPoint(const World& world, Time t);

// How Simulate ended.
struct SimulateEnd {
  bool stopped = false;  // by options.stop_signal, at a checkpoint with a snapshot after it
  int signal = 0;
  Time time = 0;
};

// Runs sim on to its end, or until *options.stop_signal is set. `resumed_at` is the time of the
// checkpoint sim was restored right after (-1 for a new run): the snapshot due there is written
// again, as the uninterrupted run wrote it. Writes every periodic snapshot into outputs.log.
SimulateEnd Simulate(Simulation& sim, OpenOutputs& outputs, const RunDirectoryOptions& options,
                     Time resumed_at);

// Writes sim's state as the snapshot at checkpoint time t into outputs.log (if any).
void WriteSnapshot(Simulation& sim, OpenOutputs& outputs, Time t);

// Feeds the events of the log at log_path before `snapshot` to `sink` (indicators written again
// for a resumed run or a branch).
Result<Ok> ReplayPrefix(const std::string& log_path, const SnapshotInfo& snapshot,
                        EventSink& sink);

// The last steps of a run that reached its end: the log's trailer, indicators.csv closed, the
// simulation destroyed, then outcome.csv (which marks the directory complete).
RunResult FinishRun(std::unique_ptr<Simulation> sim, OpenOutputs& outputs, RunSummary summary);

// A run stopped by a signal: the log and indicators.csv stay as they are, without outcome.csv.
RunResult StoppedRun(OpenOutputs& outputs, const SimulateEnd& end, const Simulation& sim,
                     const RunDirectoryOptions& options);

}  // namespace medea
