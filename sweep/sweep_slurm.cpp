#include "sweep/sweep_slurm.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "sweep/child_process.h"

namespace medea {

std::string ShellQuote(const std::string& text) {
  const bool plain = !text.empty() && text.find_first_not_of(
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+%@") == std::string::npos;
  if (plain) return text;
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::uint64_t SlurmTaskCount(const SlurmOptions& options, std::uint64_t runs) {
  const std::uint64_t wanted = options.tasks > 0 ? options.tasks : kDefaultMaxTasks;
  return std::max<std::uint64_t>(1, std::min(wanted, runs));
}

std::string SlurmScript(const SweepSpec& spec, const SlurmOptions& options, std::uint64_t runs) {
  const std::uint64_t tasks = SlurmTaskCount(options, runs);
  const std::filesystem::path out = std::filesystem::absolute(spec.out_dir);
  const std::string sweep = std::filesystem::absolute(spec.path).lexically_normal().string();
  const std::string name = std::filesystem::path(spec.path).stem().string();
  std::string s = "#!/bin/bash\n";
  s += fmt::format("# Written by `medea sweep {} --slurm`: {} runs in {} array tasks; task I runs\n"
                   "# the runs with index % {} == I. Complete runs are skipped, so resubmitting this\n"
                   "# script (or `medea sweep --slurm` again) finishes what is missing.\n",
                   sweep, runs, tasks, tasks);
  s += fmt::format("#SBATCH --job-name={}\n", ShellQuote("medea-" + name));
  s += fmt::format("#SBATCH --array=0-{}{}\n", tasks - 1,
                   options.max_running > 0 ? fmt::format("%{}", options.max_running) : "");
  s += "#SBATCH --ntasks=1\n";
  s += fmt::format("#SBATCH --cpus-per-task={}\n", options.cpus);
  s += fmt::format("#SBATCH --output={}\n", ShellQuote((out / "slurm" / "task-%A_%a.out").string()));
  if (!options.partition.empty()) s += fmt::format("#SBATCH --partition={}\n", ShellQuote(options.partition));
  if (!options.time.empty()) s += fmt::format("#SBATCH --time={}\n", ShellQuote(options.time));
  s += "set -euo pipefail\n";
  for (const std::string& line : options.setup) s += line + "\n";
  s += fmt::format("exec {} sweep {} --out {} --task \"$SLURM_ARRAY_TASK_ID\" --tasks {} --jobs {}\n",
                   ShellQuote(options.program), ShellQuote(sweep), ShellQuote(out.string()), tasks,
                   options.cpus);
  return s;
}

Result<std::string> WriteSlurmScript(const SweepSpec& spec, const SlurmOptions& options,
                                     std::uint64_t runs) {
  const std::filesystem::path dir = std::filesystem::path(spec.out_dir) / "slurm";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{"cannot create " + dir.string() + ": " + ec.message()};
  const std::string path = (dir / "sweep.sbatch").string();
  std::ofstream script(path, std::ios::binary);
  script << SlurmScript(spec, options, runs);
  script.close();
  if (!script) return Error{"cannot write " + path};
  std::filesystem::permissions(path, std::filesystem::perms::owner_exec | std::filesystem::perms::group_exec,
                               std::filesystem::perm_options::add, ec);
  return path;
}

Result<std::string> SubmitSlurmScript(const std::string& script_path, const std::string& out_dir) {
  if (!ProgramOnPath("sbatch")) {
    return Error{"sbatch not found on PATH: run this on a SLURM login node (the script is " +
                 script_path + "), or use --dry-run"};
  }
  const ChildResult r = RunChild({"sbatch", "--parsable", script_path}, "", true);
  if (!r.started || r.exit_code != 0) {
    return Error{fmt::format("sbatch {} failed (exit {}){}", script_path, r.exit_code,
                             r.error.empty() ? "" : ": " + r.error)};
  }
  std::string id = r.output.substr(0, r.output.find_first_of(";\n"));
  if (id.empty()) return Error{"sbatch printed no job id"};
  const std::string id_path = (std::filesystem::path(out_dir) / "slurm" / "job_id").string();
  std::ofstream(id_path, std::ios::binary) << id << "\n";
  return id;
}

}  // namespace medea
