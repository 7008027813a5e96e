// A sweep as a SLURM job array (docs/sweeps.md): one batch script, each array task running the
// runs of its slice (`medea sweep SWEEP --task I --tasks K`, the runs with index % K == I) into
// the same output directory, which must be on a file system every node sees.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/result.h"
#include "sweep/sweep_file.h"

namespace medea {

struct SlurmOptions {
  std::string program;            // the medea executable (absolute path)
  std::uint64_t tasks = 0;        // array size; 0: min(runs, kDefaultMaxTasks)
  std::string partition;          // empty: the cluster's default
  std::string time;               // per task, e.g. 02:00:00; empty: the partition's default
  unsigned cpus = 1;              // CPUs per task; each task runs that many runs at a time
  std::uint64_t max_running = 0;  // at most this many tasks at once (the %M of --array); 0: no limit
  std::vector<std::string> setup; // shell lines before the task runs, e.g. "module load gcc"
};

inline constexpr std::uint64_t kDefaultMaxTasks = 1000;  // SLURM's default MaxArraySize is 1001

// The number of array tasks the options ask for, for `runs` runs.
std::uint64_t SlurmTaskCount(const SlurmOptions& options, std::uint64_t runs);

// The text of the batch script.
std::string SlurmScript(const SweepSpec& spec, const SlurmOptions& options, std::uint64_t runs);

// Writes OUT/slurm/sweep.sbatch; returns its path.
Result<std::string> WriteSlurmScript(const SweepSpec& spec, const SlurmOptions& options,
                                     std::uint64_t runs);

// Submits the script with `sbatch --parsable`; returns the job id, also written to
// OUT/slurm/job_id.
Result<std::string> SubmitSlurmScript(const std::string& script_path, const std::string& out_dir);

// A word for the shell: single-quoted unless it is plain.
std::string ShellQuote(const std::string& text);

}  // namespace medea
