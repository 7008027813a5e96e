#include "cli/sweep_command.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <ostream>
#include <thread>
#include <vector>

#include "runs/scenario_files.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_layout.h"
#include "sweep/sweep_runner.h"
#include "sweep/sweep_status.h"

namespace medea {
namespace {

// --slurm: writes the batch script and submits it (or, with --dry-run, says how to).
int SubmitSweep(const SweepSpec& spec, const std::vector<SweepRun>& runs,
                const SweepCommandOptions& options, std::ostream& out, std::ostream& err) {
  SlurmOptions slurm = options.slurm_options;
  slurm.program = SelfExecutable();
  slurm.tasks = options.tasks;
  Result<std::string> script = WriteSlurmScript(spec, slurm, runs.size());
  if (!script) {
    err << "medea sweep: " << script.error() << "\n";
    return 1;
  }
  const std::uint64_t tasks = SlurmTaskCount(slurm, runs.size());
  if (options.dry_run) {
    fmt::print(out, "wrote {} ({} runs in {} array tasks); submit it with: sbatch {}\n", *script,
               runs.size(), tasks, *script);
    return 0;
  }
  Result<std::string> job = SubmitSlurmScript(*script, spec.out_dir);
  if (!job) {
    err << "medea sweep: " << job.error() << "\n";
    return 1;
  }
  fmt::print(out, "submitted job {}: {} runs in {} array tasks ({})\n", *job, runs.size(), tasks, *script);
  fmt::print(out, "progress: medea sweep status {}; when done: medea collect {}\n", spec.out_dir,
             spec.out_dir);
  return 0;
}

// Runs the sweep's runs (or --task's slice) on this machine, holding the directory's lock unless
// it is a slice (SLURM tasks share the directory).
int RunSweepHere(const SweepSpec& spec, const std::vector<SweepRun>& runs,
                 const SweepCommandOptions& options, std::ostream& out, std::ostream& err) {
  std::unique_ptr<SweepDirLock> lock;
  if (!options.task) {
    Result<std::unique_ptr<SweepDirLock>> locked = SweepDirLock::Acquire(spec.out_dir);
    if (!locked) {
      err << "medea sweep: " << locked.error() << "\n";
      return 2;
    }
    lock = std::move(locked.value());
  }
  SweepRunnerOptions runner;
  runner.program = SelfExecutable();
  runner.jobs = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  if (options.task) {
    runner.task = *options.task;
    runner.tasks = options.tasks;
  }
  runner.terminal = options.terminal;
  const SweepRunnerResult result = RunSweepLocally(spec, runs, runner, out, err);
  if (result.failed > 0) {
    fmt::print(err, "medea sweep: {} run{} failed; fix the cause and run the same command again to "
                    "run what is missing (medea sweep status {})\n",
               result.failed, result.failed == 1 ? "" : "s", spec.out_dir);
  }
  if (result.interrupted) {
    fmt::print(err, "medea sweep: interrupted; run the same command again to resume\n");
  }
  return result.failed > 0 || result.interrupted ? 1 : 0;
}

// A base scenario that cannot be opened is named as resolved, for a sweep file copied away from
// its scenarios: "\"../x.toml\" (relative to the sweep file) is /abs/x.toml: cannot open: ...".
std::string ScenarioError(const SweepSpec& spec, const std::string& error) {
  const std::string prefix = spec.scenario_path + ": cannot open";
  if (!error.starts_with(prefix) || std::filesystem::path(spec.scenario_as_written).is_absolute()) return error;
  return fmt::format("\"{}\" (relative to the sweep file) is {}{}", spec.scenario_as_written,
                     std::filesystem::absolute(spec.scenario_path).lexically_normal().string(),
                     error.substr(spec.scenario_path.size()));
}

// Before anything runs: where the runs go, as an absolute path, and what it came from.
void PrintOutDir(const SweepSpec& spec, const SweepCommandOptions& options, std::ostream& out) {
  const std::string dir = std::filesystem::absolute(spec.out_dir).lexically_normal().string();
  const std::string from = !options.out_dir.empty() ? "--out " + options.out_dir
                                                    : fmt::format("out = \"{}\" in {}", spec.out_as_written, spec.path);
  fmt::print(out, "sweep: output directory {} ({})\n", dir, from);
  out.flush();
}

}  // namespace

int SweepCommand(const SweepCommandOptions& options, std::ostream& out, std::ostream& err) {
  if (options.sweep_file.empty()) {
    err << "medea sweep: expected SWEEP (a sweep file), or: medea sweep status DIR\n";
    return 2;
  }
  Result<SweepSpec> spec = LoadSweepFile(options.sweep_file);
  if (!spec) {
    err << "medea sweep: " << spec.error() << "\n";
    return 2;
  }
  if (!options.out_dir.empty()) spec->out_dir = options.out_dir;
  // The base scenario must load; each point's values are checked by its own run, so that one
  // bad point is reported and the others still run.
  if (Result<ScenarioSpec> base = LoadScenarioFile(spec->scenario_path, {}); !base) {
    err << "medea sweep: " << spec->path << ": scenario: " << ScenarioError(*spec, base.error()) << "\n";
    return 2;
  }
  if (options.task && (options.tasks == 0 || *options.task >= options.tasks)) {
    err << "medea sweep: --task " << *options.task << ": expected an integer from 0 to --tasks - 1\n";
    return 2;
  }
  PrintOutDir(*spec, options, out);
  const std::vector<SweepRun> runs = ExpandRuns(*spec);
  if (Result<Ok> prepared = PrepareSweepDir(*spec, runs); !prepared) {
    err << "medea sweep: " << prepared.error() << "\n";
    return 2;
  }

  if (options.slurm) return SubmitSweep(*spec, runs, options, out, err);
  return RunSweepHere(*spec, runs, options, out, err);
}

}  // namespace medea
